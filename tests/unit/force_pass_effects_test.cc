// ctest-labels: unit contact rebar
// The table of force-pass effects (app/force_pass_effects.h): a scene gets the passes it
// asks for, in the table's order (the order their loads are summed in), and nothing else.
#include <rc_fdem/app/force_pass_effects.h>
#include <rc_fdem/app/model.h>
#include <rc_fdem/app/scene.h>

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
