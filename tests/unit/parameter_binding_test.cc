// ctest-labels: unit io
// Scene entries bound to their members (base/parameter_binding.h): declaring an entry
// leaves its member's default as it was, bit for bit (deal.II 9.4 writes a default with
// six digits and reads it back at once), and a value read lands in its member.
#include <rc_fdem/app/scene.h>
#include <rc_fdem/base/parameter_binding.h>
#include <rc_fdem/contact/contact_settings.h>
#include <rc_fdem/loading/constraint.h>
#include <rc_fdem/material/concrete_fracture.h>
#include <rc_fdem/material/elastic_material.h>
#include <rc_fdem/mesh/body_mesh.h>
#include <rc_fdem/output/probe.h>

#include <deal.II/base/parameter_handler.h>

#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>
#include <string>

#include "scene_fixture.h"

using namespace rc_fdem;

namespace
{
  bool
  same_bits(const double a, const double b)
  {
    return std::memcmp(&a, &b, sizeof(double)) == 0;
  }

  ::testing::AssertionResult
  same_point(const dealii::Tensor<1, 2> &a, const dealii::Tensor<1, 2> &b)
  {
    if (same_bits(a[0], b[0]) && same_bits(a[1], b[1]))
      return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << a << " != " << b;
  }

  // Declares `object`'s entries in a subsection of a fresh handler, as a scene does.
  template <typename T>
  T
  declared(dealii::ParameterHandler &prm)
  {
    T object;
    prm.enter_subsection("Section");
    object.declare_parameters(prm);
    prm.leave_subsection();
    return object;
  }
} // namespace

TEST(ParameterBinding, ContactDefaultsUnchanged)
{
  contact::ContactSettings       d, c;
  dealii::ParameterHandler prm;
  c.declare_parameters(prm);
  EXPECT_EQ(c.enabled, d.enabled);
  EXPECT_TRUE(same_bits(c.normal_penalty, d.normal_penalty));
  EXPECT_TRUE(same_bits(c.tangential_penalty_ratio, d.tangential_penalty_ratio));
  EXPECT_TRUE(same_bits(c.friction_coefficient, d.friction_coefficient));
  EXPECT_TRUE(same_bits(c.buffer, d.buffer));
}

TEST(ParameterBinding, MaterialDefaultsUnchanged)
{
  const material::ElasticMaterial  d;
  const material::ConcreteFracture fd;
  material::ElasticMaterial        m;
  material::ConcreteFracture       f;
  dealii::ParameterHandler         prm;
  m.declare_parameters(prm);
  f.declare_parameters(prm);
  for (const auto &[a, b] : {std::pair{m.density, d.density},
                             {m.young_modulus, d.young_modulus},
                             {m.poisson_ratio, d.poisson_ratio},
                             {m.viscous_damping, d.viscous_damping},
                             {m.element_damping_ratio, d.element_damping_ratio},
                             {m.joint_normal_penalty, d.joint_normal_penalty},
                             {m.joint_tangential_penalty, d.joint_tangential_penalty},
                             {f.tensile_strength, fd.tensile_strength},
                             {f.cohesion, fd.cohesion},
                             {f.friction_coefficient, fd.friction_coefficient},
                             {f.fracture_energy_mode_I, fd.fracture_energy_mode_I},
                             {f.fracture_energy_mode_II, fd.fracture_energy_mode_II},
                             {f.reload_stiffness_ratio, fd.reload_stiffness_ratio},
                             {f.compressive_strength, fd.compressive_strength},
                             {f.max_strength_factor, fd.max_strength_factor},
                             {f.max_factor_rate, fd.max_factor_rate},
                             {f.max_strain_rate, fd.max_strain_rate},
                             {f.aggregate_size, fd.aggregate_size}})
    EXPECT_TRUE(same_bits(a, b)) << a << " != " << b;
  EXPECT_EQ(f.enabled, fd.enabled);
  EXPECT_EQ(f.shear_softening, fd.shear_softening);
  EXPECT_EQ(f.cyclic, fd.cyclic);
  EXPECT_EQ(f.strain_rate_effect, fd.strain_rate_effect);
  EXPECT_EQ(f.aggregate_interlock, fd.aggregate_interlock);
  // the listing keeps the defaults as they were written
  EXPECT_EQ(prm.get("Young's modulus"), "30e9");
  EXPECT_EQ(prm.get("Maximum strength factor rate"), "1.25e4");
}

TEST(ParameterBinding, ConstraintProbeAndMeshDefaultsUnchanged)
{
  dealii::ParameterHandler      prm;
  const loading::Constraint     cd;
  const auto                    c = declared<loading::Constraint>(prm);
  EXPECT_EQ(c.selector.kind, cd.selector.kind);
  EXPECT_TRUE(same_point(c.selector.lower, cd.selector.lower));
  EXPECT_TRUE(same_point(c.selector.upper, cd.selector.upper));
  EXPECT_TRUE(same_point(c.selector.point, cd.selector.point));
  EXPECT_EQ(c.selector.body_name, cd.selector.body_name);
  EXPECT_EQ(c.constrain_x, cd.constrain_x);
  EXPECT_EQ(c.constrain_y, cd.constrain_y);
  EXPECT_TRUE(same_bits(c.velocity_x, cd.velocity_x));
  EXPECT_TRUE(same_bits(c.velocity_y, cd.velocity_y));

  dealii::ParameterHandler prm2;
  const output::Probe      pd;
  const auto               p = declared<output::Probe>(prm2);
  EXPECT_EQ(p.quantity, pd.quantity);
  EXPECT_EQ(p.component, pd.component);
  EXPECT_EQ(p.constraint_name, pd.constraint_name);

  dealii::ParameterHandler    prm3;
  const mesh::BodyMeshSource  md;
  const auto                  m = declared<mesh::BodyMeshSource>(prm3);
  EXPECT_EQ(m.kind, md.kind);
  EXPECT_TRUE(same_point(m.lower_left, md.lower_left));
  EXPECT_TRUE(same_point(m.offset, md.offset));
  EXPECT_TRUE(same_bits(m.element_size, md.element_size));
  EXPECT_EQ(m.file, md.file);
  EXPECT_EQ(m.upper_right_text, md.upper_right_text);
}

// A scene that gives only what it must: every other value is its member's default.
TEST(ParameterBinding, SceneOfDefaults)
{
  const auto scene = app::read_scene(test_support::write_scene_file(R"(
set Materials = concrete
set Bodies    = beam
set Steels    = steel
set Bars      = bar
set Constraints = hold
set Probes    = tip
subsection Body beam
  set Material           = concrete
  set Upper right corner = 1, 0.2
end
subsection Steel steel
  set Yield stress           = 400e6
  set Ultimate stress        = 600e6
  set Hardening onset strain = 0.01
  set Ultimate strain        = 0.1
end
subsection Bar bar
  set Steel        = steel
  set Start point  = 0.1, 0.05
  set End point    = 0.9, 0.05
  set Bar diameter = 0.01
end
subsection Constraint hold
  set Box upper corner = 0, 0.2
end
subsection Probe tip
  set Selector = nearest vertex
  set Point    = 1, 0.2
end
)",
                                                                    "defaults"));
  const app::Scene d;
  EXPECT_EQ(scene.name, "scene");
  EXPECT_EQ(scene.plane, d.plane);
  EXPECT_TRUE(same_bits(scene.thickness, d.thickness));
  EXPECT_EQ(scene.gravity, d.gravity);
  EXPECT_TRUE(same_bits(scene.gravity_x, d.gravity_x));
  EXPECT_TRUE(same_bits(scene.gravity_y, d.gravity_y));
  EXPECT_TRUE(same_bits(scene.max_triangles, d.max_triangles));
  EXPECT_TRUE(same_bits(scene.time.end_time, d.time.end_time));
  EXPECT_TRUE(same_bits(scene.time.time_step, d.time.time_step));
  EXPECT_TRUE(same_bits(scene.time.safety_factor, d.time.safety_factor));
  EXPECT_TRUE(same_bits(scene.time.energy_residual_bound, d.time.energy_residual_bound));
  EXPECT_EQ(scene.output.directory, "output/scene");
  EXPECT_TRUE(same_bits(scene.output.vtu_interval, d.output.vtu_interval));
  EXPECT_TRUE(same_bits(scene.output.history_interval, d.output.history_interval));
  EXPECT_TRUE(same_bits(scene.output.checkpoint_interval, d.output.checkpoint_interval));
  EXPECT_EQ(scene.output.crack_pictures, d.output.crack_pictures);
  EXPECT_TRUE(scene.impacts.stages.empty());
  EXPECT_TRUE(same_bits(scene.impacts.removal_lift, app::ImpactSequenceInput().removal_lift));

  const app::Body body;
  ASSERT_EQ(scene.bodies.size(), 1u);
  EXPECT_EQ(scene.bodies[0].initial_velocity, body.initial_velocity);
  EXPECT_EQ(scene.bodies[0].role, body.role);
  EXPECT_EQ(scene.bodies[0].bearing, body.bearing);
  EXPECT_TRUE(same_point(scene.bodies[0].bearing_point, body.bearing_point));
  EXPECT_TRUE(same_bits(scene.bodies[0].mass, body.mass));

  const app::SteelInput steel;
  ASSERT_EQ(scene.reinforcement.steels.size(), 1u);
  EXPECT_TRUE(same_bits(scene.reinforcement.steels[0].law.elastic_modulus, steel.law.elastic_modulus));
  EXPECT_TRUE(same_bits(scene.reinforcement.steels[0].law.elastic_modulus, 200e9));
  EXPECT_TRUE(same_bits(scene.reinforcement.steels[0].law.hardening_exponent, 2.0));
  EXPECT_TRUE(same_bits(scene.reinforcement.steels[0].unloading_beta, steel.unloading_beta));
  EXPECT_TRUE(
    same_bits(scene.reinforcement.steels[0].post_yield_slip_coefficient, steel.post_yield_slip_coefficient));

  const app::BarLineInput bar;
  ASSERT_EQ(scene.reinforcement.bars.size(), 1u);
  const auto &b = scene.reinforcement.bars[0];
  EXPECT_EQ(b.copies, bar.copies);
  EXPECT_EQ(b.count, bar.count);
  EXPECT_TRUE(same_bits(b.offset_x, bar.offset_x));
  EXPECT_TRUE(same_bits(b.curvature_length, bar.curvature_length));
  EXPECT_TRUE(same_bits(b.foundation_coefficient, bar.foundation_coefficient));
  EXPECT_TRUE(same_bits(b.curvature_yield_weight, bar.curvature_yield_weight));
  EXPECT_TRUE(same_bits(b.crack_spacing, bar.crack_spacing));
  EXPECT_FALSE(b.probe);

  // the values given landed in their members
  EXPECT_TRUE(same_point(scene.bodies[0].mesh.upper_right, dealii::Point<2>(1.0, 0.2)));
  EXPECT_TRUE(same_bits(b.end_x, 0.9));
  EXPECT_TRUE(same_bits(scene.reinforcement.steels[0].law.yield_stress, 400e6));
  EXPECT_EQ(scene.probes[0].selector.kind, loading::NodeSelector::Kind::nearest_vertex);
  EXPECT_TRUE(same_point(scene.probes[0].selector.point, dealii::Point<2>(1.0, 0.2)));
  // the default texts are those of the listing (the scene's hash in a checkpoint)
  bool found = false;
  for (const auto &[name, value] : scene.entries)
    if (name == "Time/End time")
      {
        found = true;
        EXPECT_EQ(value, "1e-3");
      }
  EXPECT_TRUE(found);
}

TEST(ParameterBinding, DefaultThatWouldMoveIsRefused)
{
  // deal.II would write 0.1234567 as 0.123457 and read that back
  double                   x = 0.1234567;
  dealii::ParameterHandler prm;
  EXPECT_THROW(add_parameter(prm, "x", x, "", dealii::Patterns::Double()), std::logic_error);

  double                   y = 0.1234567;
  dealii::ParameterHandler prm2;
  add_parameter(prm2, "y", y, "", dealii::Patterns::Double(), "0.1234567");
  EXPECT_EQ(prm2.get("y"), "0.1234567");
  EXPECT_TRUE(same_bits(y, 0.1234567));

  double                   z = 3e6;
  dealii::ParameterHandler prm3;
  EXPECT_THROW(add_parameter(prm3, "z", z, "", dealii::Patterns::Double(), "3e5"), std::logic_error);
}

TEST(ParameterBinding, SelectionsFlagsAndPairs)
{
  enum class Colour
  {
    red,
    green
  };
  Colour      colour = Colour::green;
  bool        x = true, y = true;
  double      a = 0.0, b = -9.81;
  std::string name;

  dealii::ParameterHandler prm;
  add_selection(prm, "Colour", colour, {{"red", Colour::red}, {"green", Colour::green}}, "");
  add_flags(prm, "Directions", {{"x", &x}, {"y", &y}}, "");
  add_pair(prm, "Pair", a, b, "");
  add_parameter(prm, "Name", name, "", dealii::Patterns::Anything());
  EXPECT_EQ(prm.get("Colour"), "green");
  EXPECT_EQ(prm.get("Directions"), "x, y");
  EXPECT_EQ(prm.get("Pair"), "0, -9.81");
  EXPECT_TRUE(same_bits(b, -9.81));

  prm.parse_input_from_string("set Colour = red\nset Directions = y\nset Pair = 1.5, 2e-3\n"
                              "set Name = beam\n");
  EXPECT_EQ(colour, Colour::red);
  EXPECT_FALSE(x);
  EXPECT_TRUE(y);
  EXPECT_TRUE(same_bits(a, 1.5));
  EXPECT_TRUE(same_bits(b, 2e-3));
  EXPECT_EQ(name, "beam");
}
