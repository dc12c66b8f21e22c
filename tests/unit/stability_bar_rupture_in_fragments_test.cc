// ctest-labels: stability verification
//
// Hard case (doc/verification_stability.md 4): bars that rupture inside concrete that is
// breaking into pieces around them. The rebar determinism scene (a reinforced bar stretched
// by its initial velocity field, tests/scenes/rebar_determinism) run through every pass.
#include "stability_run.h"

#include <rc_fdem/rebar/rebar_pass.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

using namespace rc_fdem;

TEST(Stability, BarsRuptureInsideFragmentingConcrete)
{
  const auto file = std::filesystem::path(__FILE__).parent_path().parent_path() / "scenes" /
                    "rebar_determinism" / "scene.prm";
  const app::Scene scene = app::read_scene(file.string());
  app::Model       m     = app::build_model(scene);
  const auto      &B     = m.rebar->bar_joints;
  const auto r = test_support::run_checked(
    m, scene.time.end_time, 0.5, 20, 1, [&](const ExplicitSolver &, const energy::EnergyLedger &l) {
      if (std::getenv("RC_FDEM_TRACE"))
        {
          unsigned ruptured = 0;
          for (unsigned j = 0; j < B.n; ++j)
            ruptured += B.status[j] == rebar::BarJointStatus::broken;
          std::printf("t %.4e kinetic %.4e residual %.3e fracture %.4e other %.4e ruptured %u broken %u\n",
                      l.time, l.kinetic, l.relative_residual(), l.fracture, l.other_dissipated, ruptured,
                      test_support::count_broken_joints(m));
        }
    });
  unsigned ruptured = 0, open = 0, broken_near = 0;
  const auto &X = m.mesh.reference_x, &Y = m.mesh.reference_y;
  for (unsigned j = 0; j < B.n; ++j)
    {
      open += B.status[j] != rebar::BarJointStatus::bonded;
      if (B.status[j] != rebar::BarJointStatus::broken)
        continue;
      ++ruptured;
      // the concrete around the rupture: removed joints within 20 mm (4 elements) of the crossed edge
      const double px = 0.5 * (X[B.edge_node0[j]] + X[B.edge_node1[j]]), py = 0.5 * (Y[B.edge_node0[j]] + Y[B.edge_node1[j]]);
      for (const auto &b : m.fracture_groups[0].broken)
        broken_near += std::hypot(0.5 * (X[b.node_a0] + X[b.node_a1]) - px, 0.5 * (Y[b.node_a0] + Y[b.node_a1]) - py) < 0.02;
    }
  std::printf("rupture: %lu steps, largest relative residual %.3e, fastest node %.2f m/s, %u inverted; "
              "%u bar joints ruptured, %u open of %u; %u broken concrete joints (%u within 20 mm of a rupture), %u pieces\n",
              r.steps, r.max_residual, r.fastest, r.inverted, ruptured, open, B.n,
              test_support::count_broken_joints(m), broken_near, test_support::count_pieces(m, 0));
  // measured: residual 1.1e-5, fastest node 66 m/s, 1 bar joint ruptured, 56 removed concrete
  // joints within 20 mm of it, 895 broken in all, 131 pieces. Speed bound: 4 x the fastest
  // initial speed (25 m/s at the ends).
  test_support::expect_sound(r, 2e-3, 100.0);
  EXPECT_GE(ruptured, 1u);
  EXPECT_GE(broken_near, 20u);
  EXPECT_GE(test_support::count_pieces(m, 0), 50u);
}
