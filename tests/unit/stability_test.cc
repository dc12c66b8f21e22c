// ctest-labels: stability verification
//
// The hard-case suite (doc/verification_stability.md): scenes that push one thing to
// its limit, each run through every pass the application builds, with the energy
// checked every few steps. Every case asserts a finite state, no inverted triangle, no
// node faster than a physical bound, and the energy residual under the bound stated
// with the case; most assert a figure of their own as well.

#include <gtest/gtest.h>

#include "stability_run.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

using namespace rc_fdem;

namespace
{
  using test_support::CheckedRun;
  using test_support::expect_sound;
  using test_support::run_checked;

  // the placeholder takes the entries a case adds (see with())
  const std::string concrete_material = test_support::fracturing_concrete("%EXTRA%");

  std::string
  with(std::string text, const std::string &key, const std::string &value)
  {
    const auto at = text.find(key);
    if (at != std::string::npos)
      text.replace(at, key.size(), value);
    return text;
  }

  // A concrete bar stretched and squeezed by its initial velocity field: it fragments.
  std::string
  fragmenting_bar(const std::string &extra_material = "")
  {
    return with(R"(
set Name      = bar
set Materials = concrete
set Bodies    = bar
subsection Model
  set Thickness = 0.05
end
)" + concrete_material +
                  R"(
subsection Body bar
  set Material           = concrete
  set Lower left corner  = 0, 0
  set Upper right corner = 0.2, 0.04
  set Element size       = 0.005
  set Initial velocity   = 6*(2*x/0.2 - 1); -1*(2*y/0.04 - 1)
end
)",
                "%EXTRA%", extra_material);
  }
} // namespace

// A free square spinning through more than a full turn: the finite-strain triangle and
// the joints' mid-line frame are objective, so a rigid rotation stores no energy and
// breaks nothing; kinetic energy stays (no damping) to the residual.
TEST(Stability, SpinningFragmentIsObjective)
{
  const double omega = 300.0; // rad/s; centrifugal stress about 0.1 MPa << f_t
  std::ostringstream velocity;
  velocity << -omega << "*(y - 0.05); " << omega << "*(x - 0.05)";
  app::Model m = test_support::model_from_text(
    with(with(R"(
set Name      = spin
set Materials = concrete
set Bodies    = block
subsection Model
  set Thickness = 0.1
end
)" + concrete_material + R"(
subsection Body block
  set Material           = concrete
  set Lower left corner  = 0, 0
  set Upper right corner = 0.1, 0.1
  set Element size       = 0.01
  set Initial velocity   = %V%
end
)",
              "%EXTRA%", ""),
         "%V%", velocity.str()),
    "spin");
  const double turns = 1.2, end_time = turns * 2.0 * M_PI / omega;
  const CheckedRun r = run_checked(m, end_time, 0.5, 100);
  expect_sound(r, 1e-4, 50.0);
  // rigid rotation: the kinetic energy is the initial one, no joint damaged
  EXPECT_NEAR(r.last.kinetic / r.first.kinetic, 1.0, 1e-4);
  unsigned int damaged = 0;
  for (const auto &g : m.fracture_groups)
    damaged += g.n_damaged() + g.broken.size();
  EXPECT_EQ(damaged, 0u);
  // it really turned: a corner came back near where it started after 1.2 turns
  // (rotated by 0.2 turn = 72 degrees: the distance is 2 r sin(36 deg))
  const double r0 = std::hypot(m.mesh.reference_x[0] - 0.05, m.mesh.reference_y[0] - 0.05);
  const double moved = std::hypot(m.state.x[0] - m.mesh.reference_x[0], m.state.y[0] - m.mesh.reference_y[0]);
  EXPECT_NEAR(moved, 2.0 * r0 * std::sin(0.2 * M_PI), 0.02 * r0);
}

// The fragmenting bar at 0.99 dt_critical: the bound on the time step holds with the
// joints softening, breaking and their faces in contact.
TEST(Stability, FragmentingBarAtNearlyCriticalStep)
{
  app::Model m = test_support::model_from_text(fragmenting_bar(), "bar099");
  const CheckedRun r = run_checked(m, 4e-4, 0.99, 20);
  expect_sound(r, 2e-3, 200.0);
  EXPECT_GT(m.fracture_groups[0].broken.size(), 50u); // it did fragment
}

// Joint penalty 1000 E: a very stiff bond lowers dt_critical in proportion to
// 1 / sqrt(p_n), and the run stays balanced at that step.
TEST(Stability, StiffJointPenalty)
{
  app::Model m = test_support::model_from_text(
    fragmenting_bar("  set Joint normal penalty     = 3e13\n  set Joint tangential penalty = 3e13\n"),
    "stiff");
  app::Model reference = test_support::model_from_text(fragmenting_bar(), "stiff_reference");
  // p_n 100 x the default 10 E: dt_critical falls by sqrt(100) where the joints bound it;
  // at the default the triangles and contact bound it a little lower (measured 8.35)
  const double ratio = reference.critical.dt_critical / m.critical.dt_critical;
  EXPECT_GT(ratio, 7.0);
  EXPECT_LE(ratio, 10.0 + 1e-9);
  const CheckedRun r = run_checked(m, 2e-4, 0.5, 50);
  expect_sound(r, 2e-3, 200.0);
}

// A long run: 10^6 steps of a small vibrating block of intact concrete joints, with no
// energy drift past the bound. Measured (doc/verification_stability.md): the residual
// oscillates by about 4e-4 and drifts to 1.2e-3 over the 10^6 steps, mostly the
// trapezoid work of the joints measured in their turning frame.
TEST(Stability, MillionStepsWithoutDrift)
{
  app::Model m = test_support::model_from_text(with(R"(
set Name      = long
set Materials = concrete
set Bodies    = block
subsection Model
  set Thickness = 0.05
end
)" + concrete_material + R"(
subsection Body block
  set Material           = concrete
  set Lower left corner  = 0, 0
  set Upper right corner = 0.04, 0.02
  set Element size       = 0.01
  set Initial velocity   = 0.2*(2*x/0.04 - 1); 0
end
)",
                                                    "%EXTRA%", ""),
                                               "long");
  const double   dt = 0.5 * m.critical.dt_critical;
  const CheckedRun r = run_checked(m, 1e6 * dt, 0.5, 1000);
  EXPECT_GE(r.steps, 1000000ul);
  std::printf("long run: %lu steps, largest relative residual %.3e, final %.3e; joint work left in "
              "fracture dissipation %.3e J of %.3e J\n",
              r.steps, r.max_residual, r.last.relative_residual(), r.last.fracture, r.last.scale);
  expect_sound(r, 2e-3, 10.0);
  EXPECT_EQ(m.fracture_groups[0].n_damaged(), 0u); // elastic throughout
  // still vibrating with the energy it started with (no damping), but for the small loops the
  // rate effect draws before the peak: the strength factor follows the opening rate, so the
  // pre-peak curve is higher while a joint opens than while it closes (doc/theory/
  // concrete_joint.md 6.1). The ledger books that work as fracture dissipation; measured
  // 0.70 % of the energy over the 10^6 steps since the factor's cap is per unit time
  // (1.25e4/s x dt; with 1e-3 per step, session 6: 0.043 %)
  EXPECT_LT(r.last.fracture, 1e-2 * r.first.kinetic);
  EXPECT_NEAR((r.last.kinetic + r.last.strain + r.last.bond + r.last.fracture) / r.first.kinetic, 1.0, 2e-3);
}
