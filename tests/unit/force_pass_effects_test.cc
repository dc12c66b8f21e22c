// ctest-labels: unit contact rebar
// The table of force-pass effects (app/force_pass_effects.h): a scene gets the passes it
// asks for, in the table's order (the order their loads are summed in), and nothing else;
// a row declares the effect's own global entries.
#include <rc_fdem/app/force_pass_effects.h>
#include <rc_fdem/app/model.h>
#include <rc_fdem/app/scene.h>
#include <rc_fdem/base/input_error.h>

#include <deal.II/base/parameter_handler.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

using namespace rc_fdem;

namespace
{
  const std::filesystem::path scenes =
    std::filesystem::absolute(std::filesystem::path(__FILE__).parent_path().parent_path() / "scenes");

  std::vector<std::string>
  pass_names(const app::Model &model)
  {
    std::vector<std::string> names;
    for (const auto &p : model.force_passes)
      names.push_back(p->effect_name());
    return names;
  }
} // namespace

TEST(ForcePassEffects, TheTableNamesContactInterlockAndBarsInTheOrderTheirLoadsAreSummed)
{
  std::vector<std::string> names;
  for (const auto &e : app::force_pass_effects())
    names.emplace_back(e.name);
  EXPECT_EQ(names, (std::vector<std::string>{"contact", "aggregate interlock", "bars"}));
}

TEST(ForcePassEffects, AReinforcedFracturingSceneGetsEveryPassInTableOrder)
{
  // contact between the beam, plate and supports, interlock of its concrete, its bars
  const app::Scene scene = app::read_scene((scenes / "rebar_determinism" / "scene.prm").string());
  const app::Model model = app::build_model(scene, 1);
  const auto       names = pass_names(model);
  ASSERT_EQ(names.size(), 3u);
  EXPECT_EQ(names[0].rfind("contact", 0), 0u) << names[0];
  EXPECT_EQ(names[1], "aggregate interlock");
  EXPECT_EQ(names[2].rfind("bars", 0), 0u) << names[2];
  ASSERT_NE(model.rebar, nullptr);
  EXPECT_EQ(static_cast<const ForcePass *>(model.rebar), model.force_passes[2].get());
  EXPECT_EQ(model.loads.fx.size(), model.state.n_nodes());
}

TEST(ForcePassEffects, AnElasticBodyAloneGetsNoPassAndNoLoadArrays)
{
  const app::Scene scene = app::read_scene((scenes / "cantilever" / "scene.prm").string());
  const app::Model model = app::build_model(scene, 1);
  EXPECT_TRUE(model.force_passes.empty());
  EXPECT_EQ(model.rebar, nullptr);
  EXPECT_TRUE(model.loads.fx.empty());
}

// A row may declare the effect's own global entries: contact's 'Contact' subsection,
// bound to Scene::contact; interlock and bars have theirs in other sections.
TEST(ForcePassEffects, TheContactRowDeclaresTheContactSection)
{
  const auto &table = app::force_pass_effects();
  ASSERT_EQ(table.size(), 3u);
  ASSERT_NE(table[0].declare_entries, nullptr);
  ASSERT_NE(table[0].check_entries, nullptr);
  EXPECT_EQ(table[1].declare_entries, nullptr);
  EXPECT_EQ(table[2].declare_entries, nullptr);

  app::Scene               scene;
  dealii::ParameterHandler prm;
  table[0].declare_entries(prm, scene);
  prm.parse_input_from_string("subsection Contact\n  set Friction coefficient = 0.4\nend\n");
  EXPECT_EQ(scene.contact.friction_coefficient, 0.4);
  table[0].check_entries(scene);

  prm.parse_input_from_string("subsection Contact\n  set Tangential penalty ratio = 0\nend\n");
  EXPECT_THROW(table[0].check_entries(scene), InputError);
}
