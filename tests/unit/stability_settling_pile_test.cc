// ctest-labels: stability verification
//
// Hard case (doc/verification_stability.md 4): a block of very weak concrete dropped on a
// rigid floor shatters, and its loose fragments settle into a pile under gravity.
#include "stability_run.h"

#include <cstdio>
#include <cstdlib>
#include <string>

using namespace rc_fdem;

namespace
{
  // A 200 x 100 mm block, 20 mm triangles, f_t = 0.5 MPa (the least the input check allows), arriving at 2 m/s (as if dropped
  // from 0.2 m) on a fixed steel floor 1 mm below it; gravity on.
  const char *pile_scene = R"(
set Name      = pile
set Materials = concrete, steel
set Bodies    = block, floor
subsection Model
  set Thickness = 0.1
  set Gravity   = true
end
subsection Contact
  set Friction coefficient = 0.5
end
subsection Material concrete
  set Density                 = 2400
  set Young's modulus         = 30e9
  set Poisson's ratio         = 0.2
  set Viscous damping         = 5e5
  set Fracture                = true
  set Tensile strength        = 0.5e6
  set Cohesion                = 1e6
  set Friction coefficient    = 0.8
  set Fracture energy mode I  = 1
  set Fracture energy mode II = 10
end
subsection Material steel
  set Density         = 7850
  set Young's modulus = 200e9
  set Poisson's ratio = 0.3
end
subsection Body block
  set Material           = concrete
  set Lower left corner  = 0, 0.001
  set Upper right corner = 0.2, 0.101
  set Element size       = 0.02
  set Initial velocity   = 0; -2
end
subsection Body floor
  set Material           = steel
  set Role               = support
  set Lower left corner  = -0.3, -0.05
  set Upper right corner = 0.5, 0
  set Element size       = 0.05
end
)";
} // namespace

TEST(Stability, ShatteredBlockSettlesOnTheFloor)
{
  app::Model   m = test_support::model_from_text(pile_scene, "pile");
  const double end_time = std::getenv("RC_FDEM_END") ? std::atof(std::getenv("RC_FDEM_END")) : 0.05;
  const unsigned int n = m.mesh.n_triangles;
  double peak_kinetic = 0.0;
  const auto r = test_support::run_checked(
    m, end_time, 0.5, 200, 1, [&](const ExplicitSolver &, const energy::EnergyLedger &l) {
      peak_kinetic = std::max(peak_kinetic, l.kinetic);
      if (std::getenv("RC_FDEM_TRACE"))
        if (l.time > (std::getenv("RC_FDEM_FROM") ? std::atof(std::getenv("RC_FDEM_FROM")) : 0.0))
        std::printf("t %.6e strain %.5e bond %.5e kinetic %.4e residual %.3e fracture %.4e stored %.4e viscous %.4e broken %u pieces %u\n",
                    l.time, l.strain, l.bond, l.kinetic, l.relative_residual(), l.fracture, l.other_stored, l.viscous,
                    test_support::count_broken_joints(m), test_support::count_pieces(m, 0));
    });
  double lowest = 1e30, highest = -1e30;
  for (unsigned int i = 0; i < m.mesh.n_nodes(); ++i)
    if (m.mesh.triangle_body[i % n] == 0)
      lowest = std::min(lowest, m.state.y[i]), highest = std::max(highest, m.state.y[i]);
  std::printf("pile: %lu steps, largest relative residual %.3e, fastest node %.2f m/s, %u inverted; "
              "kinetic energy %.3e J at the end, %.3e J at most; %u broken joints, %u pieces; "
              "lowest node y = %.3e m, highest %.4f m\n",
              r.steps, r.max_residual, r.fastest, r.inverted, r.last.kinetic, peak_kinetic,
              test_support::count_broken_joints(m), test_support::count_pieces(m, 0), lowest, highest);
  // measured (0.05 s, 360 000 steps): residual 1.05e-4 (2.2e-3 before the viscous work of the
  // ledger's half kick was counted), fastest node 2.0 m/s, kinetic energy 5 % of the arrival's,
  // 21 pieces, no node below the floor. Speed bound: 2 x the arrival speed.
  test_support::expect_sound(r, 2e-3, 4.0);
  EXPECT_GE(test_support::count_pieces(m, 0), 15u);
  // most of the energy is gone into fracture, friction and viscosity: the fragments bounce
  // (the contact penalty is elastic) but keep less than a tenth of the arrival's kinetic energy
  EXPECT_LT(r.last.kinetic, 0.1 * peak_kinetic);
  EXPECT_GT(lowest, -1e-3); // nothing sank through the floor (penetration under 1 mm)
}
