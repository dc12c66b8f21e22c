// ctest-labels: unit contact rebar
// The table of effects (app/effects.h): a scene gets the effects it asks for, the force
// passes in the table's order (the order their loads are summed in), and nothing else;
// the in-solver effects (damping, gravity, fracture) set their part of the model only
// when asked; each row states itself in the run's report; a row declares the effect's
// own global entries.
#include <rc_fdem/app/effects.h>
#include <rc_fdem/app/model.h>
#include <rc_fdem/app/scene.h>
#include <rc_fdem/base/input_error.h>

#include <deal.II/base/parameter_handler.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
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

  // the report lines of every row, by name
  std::vector<std::pair<std::string, std::string>>
  descriptions(const app::Scene &scene, const app::Model &model)
  {
    std::vector<std::pair<std::string, std::string>> lines;
    for (const auto &e : app::effects())
      lines.emplace_back(e.name, e.describe(scene, model));
    return lines;
  }

  // the cantilever scene with `entries` added at the top of its subsection `section`
  // (a subsection may be opened only once), in a file of its own
  app::Scene
  cantilever_with(const std::string &section, const std::string &entries, const std::string &tag)
  {
    std::ifstream      in(scenes / "cantilever" / "scene.prm");
    std::ostringstream read;
    read << in.rdbuf();
    std::string       text   = read.str();
    const std::string opened = "subsection " + section + "\n";
    const auto        at     = text.find(opened);
    EXPECT_NE(at, std::string::npos) << section;
    text.insert(at + opened.size(), entries);
    const auto file = std::filesystem::temp_directory_path() / ("rc_fdem_effects_test_" + tag + ".prm");
    std::ofstream(file) << text;
    auto scene = app::read_scene(file.string());
    std::filesystem::remove(file);
    return scene;
  }
} // namespace

TEST(Effects, TheTableNamesTheInSolverEffectsThenTheForcePassesInTheOrderTheirLoadsAreSummed)
{
  std::vector<std::string> names;
  for (const auto &e : app::effects())
    {
      names.emplace_back(e.name);
      EXPECT_NE(e.plan, nullptr) << e.name;
      EXPECT_NE(e.describe, nullptr) << e.name;
    }
  EXPECT_EQ(names, (std::vector<std::string>{"viscous damping", "gravity", "fracture", "contact",
                                             "aggregate interlock", "bars", "bonded bars"}));
}

TEST(Effects, AReinforcedFracturingSceneGetsEveryPassInTableOrder)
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
  // fracture: one group of concrete joints, taken out of the elastic set
  ASSERT_EQ(model.fracture_groups.size(), 1u);
  EXPECT_GT(model.fracture_groups[0].joints.n_joints, 0u);
  EXPECT_EQ(model.fracture_groups[0].joints.n_joints + model.joints.n_joints, model.mesh.joints.size());
  // every row the scene asks for states itself, gravity and bonded bars (off here) do not
  for (const auto &[name, text] : descriptions(scene, model))
    {
      if (name == "gravity" || name == "bonded bars")
        {
          EXPECT_EQ(text, "");
        }
      else
        EXPECT_TRUE(!text.empty() && text.back() == '\n') << name << ": '" << text << "'";
    }
}

TEST(Effects, AnElasticBodyAloneGetsNoEffectAtAll)
{
  const app::Scene scene = app::read_scene((scenes / "cantilever" / "scene.prm").string());
  const app::Model model = app::build_model(scene, 1);
  EXPECT_TRUE(model.force_passes.empty());
  EXPECT_EQ(model.rebar, nullptr);
  EXPECT_TRUE(model.loads.fx.empty());
  EXPECT_TRUE(model.fracture_groups.empty());
  EXPECT_EQ(model.joints.n_joints, model.mesh.joints.size()); // every joint an elastic bond
  EXPECT_FALSE(model.damping);
  EXPECT_FALSE(model.gravity);
  for (const double eta : model.triangles.viscosity)
    ASSERT_EQ(eta, 0.0);
  for (const auto &[name, text] : descriptions(scene, model))
    EXPECT_EQ(text, "") << name;
}

// The damping row: a viscosity per triangle, the given one or the one that gives the
// element's highest mode the given fraction of critical damping; it selects the damped
// kernel and enters dt_critical (the viscous term lowers the bound).
TEST(Effects, TheDampingRowSetsEachTrianglesViscosityAndLowersTheBound)
{
  const app::Model plain = app::build_model(app::read_scene((scenes / "cantilever" / "scene.prm").string()), 1);

  const app::Scene given = cantilever_with("Material concrete", "  set Viscous damping = 2e5\n", "given");
  const app::Model viscous = app::build_model(given, 1);
  EXPECT_TRUE(viscous.damping);
  for (const double eta : viscous.triangles.viscosity)
    ASSERT_EQ(eta, 2e5);
  EXPECT_LT(viscous.critical.dt_critical, plain.critical.dt_critical);
  EXPECT_NE(descriptions(given, viscous)[0].second.find("viscous damping: concrete 200000 Pa s\n"), std::string::npos);

  const app::Scene ratio = cantilever_with("Material concrete", "  set Element damping ratio = 1\n", "ratio");
  const app::Model critical = app::build_model(ratio, 1);
  EXPECT_TRUE(critical.damping);
  // the cantilever's triangles are all alike (a structured mesh): one viscosity, the
  // critical one of their highest mode, 2 sqrt(k m) / (area-weighted strain rate) ~ rho c h
  const double eta = critical.triangles.viscosity[0];
  const double rho_c_h = 2400 * std::sqrt(30e9 / 2400) * 0.025;
  EXPECT_GT(eta, 0.1 * rho_c_h);
  EXPECT_LT(eta, 10.0 * rho_c_h);
  for (const double v : critical.triangles.viscosity)
    ASSERT_NEAR(v, eta, 1e-9 * eta);
  EXPECT_TRUE(std::regex_search(descriptions(ratio, critical)[0].second,
                                std::regex("viscous damping: concrete, 1 of critical in each triangle's highest mode")));
}

// The gravity row: the kernel's gravity variant and its acceleration, nothing else.
TEST(Effects, TheGravityRowSetsTheAcceleration)
{
  const app::Scene scene = cantilever_with("Model", "  set Gravity = true\n  set Gravitational acceleration = 0.5, -9.81\n", "gravity");
  const app::Model model = app::build_model(scene, 1);
  EXPECT_TRUE(model.gravity);
  EXPECT_EQ(model.gravity_x, 0.5);
  EXPECT_EQ(model.gravity_y, -9.81);
  EXPECT_FALSE(model.damping);
  EXPECT_TRUE(model.force_passes.empty());
  EXPECT_EQ(descriptions(scene, model)[1].second, "    gravity: (0.5, -9.81) m/s^2\n");
}

// A row may declare the effect's own global entries: contact's 'Contact' subsection,
// bound to Scene::contact; interlock and bars have theirs in other sections.
TEST(Effects, TheContactRowDeclaresTheContactSection)
{
  const auto &all = app::effects();
  ASSERT_EQ(all.size(), 7u);
  for (const auto &e : all)
    {
      if (std::string(e.name) != "contact")
        {
          EXPECT_EQ(e.declare_entries, nullptr) << e.name;
        }
    }
  const auto &contact = all[3];
  ASSERT_EQ(std::string(contact.name), "contact");
  ASSERT_NE(contact.declare_entries, nullptr);
  ASSERT_NE(contact.check_entries, nullptr);

  app::Scene               scene;
  dealii::ParameterHandler prm;
  contact.declare_entries(prm, scene);
  prm.parse_input_from_string("subsection Contact\n  set Friction coefficient = 0.4\nend\n");
  EXPECT_EQ(scene.contact.friction_coefficient, 0.4);
  contact.check_entries(scene);

  prm.parse_input_from_string("subsection Contact\n  set Tangential penalty ratio = 0\nend\n");
  EXPECT_THROW(contact.check_entries(scene), InputError);
}
