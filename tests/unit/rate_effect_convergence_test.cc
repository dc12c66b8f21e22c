// ctest-labels: convergence fracture
// Mesh objectivity of the strain-rate effect (doc/mesh_convergence.md): a concrete prism
// pulled apart at a constant strain rate must reach the same peak force on meshes of
// different element size, hence different time steps. The dynamic increase factor rises
// towards its target at most at `Maximum strength factor rate` per unit time; a cap per
// time step (the entry before session 8) let it rise twice as fast when the mesh, and with it
// dt, was refined, and the peak force grew with refinement: here 1.066 times the coarse
// peak at 5 mm with a fixed cap of 3e-4 per step, against 0.995 with the cap per unit time.

#include <gtest/gtest.h>

#include "scene_fixture.h"

#include <algorithm>
#include <cmath>
#include <sstream>

using namespace rc_fdem;

namespace
{
  constexpr double length = 0.1, depth = 0.02, thickness = 0.05; // m
  constexpr double f_t = 3.0e6, strain_rate = 1.0;               // Pa, 1/s

  struct PeakForce
  {
    double force = 0.0; // N, the largest reaction of the fixed end along x
    double dt    = 0.0; // s
  };

  /** Pulls the prism's right end at strain_rate x length until its force has fallen well past the peak. */
  PeakForce
  pull(const double element_size)
  {
    std::ostringstream s;
    s << "set Name = prism\nset Materials = concrete\nset Bodies = prism\n"
         "set Constraints = fixed, pulled\n"
         "subsection Model\n set Thickness = "
      << thickness
      << "\nend\n"
         "subsection Material concrete\n set Density = 2400\n set Young's modulus = 30e9\n"
         " set Poisson's ratio = 0.2\n set Viscous damping = 1e5\n set Fracture = true\n"
         " set Tensile strength = "
      << f_t
      << "\n set Cohesion = 6e6\n set Friction coefficient = 0.8\n"
         " set Fracture energy mode I = 100\n set Fracture energy mode II = 1000\n"
         " set Strain rate effect = true\n set Compressive strength = 40e6\n"
         " set Maximum strength factor rate = 2e3\nend\n"
         "subsection Body prism\n set Material = concrete\n set Mesh = rectangle\n"
         " set Lower left corner = 0, 0\n set Upper right corner = "
      << length << ", " << depth << "\n set Element size = " << element_size
      << "\nend\n"
         "subsection Constraint fixed\n set Selector = box\n"
         " set Box lower corner = -1e-6, -1e-6\n set Box upper corner = 1e-6, 1\n"
         " set Directions = x, y\n set Velocity = 0, 0\nend\n"
         "subsection Constraint pulled\n set Selector = box\n"
         " set Box lower corner = "
      << length - 1e-6 << ", -1e-6\n set Box upper corner = " << length + 1e-6
      << ", 1\n set Directions = x\n set Velocity = " << strain_rate * length << ", 0\nend\n";
    app::Model m = test_support::model_from_text(s.str(), "rate_prism");
    std::vector<ForcePass *> passes;
    ExplicitSolver solver(test_support::full_solver_parts(m, passes), 0.5 * m.critical.dt_critical, 1);
    PeakForce    peak{0.0, solver.time_step()};
    const auto  &fixed = m.constraints[0];
    // the static peak is reached near 1.1e-4 of strain (the joints add a tenth of
    // compliance); 400 us of pulling reaches 4e-4, far past any factor up to 2
    const auto n = static_cast<unsigned long>(std::ceil(400e-6 / solver.time_step()));
    for (unsigned long k = 0; k < n; ++k)
      {
        solver.step();
        double rx = 0.0, ry = 0.0;
        fixed.reaction(m.state, rx, ry);
        peak.force = std::max(peak.force, -rx); // the fixed end pulls back (-x)
      }
    return peak;
  }
} // namespace

TEST(RateEffectConvergence, PeakForceOfAPulledPrismDoesNotDependOnTheMesh)
{
  const PeakForce coarse = pull(0.01), fine = pull(0.005);
  const double    static_peak = f_t * depth * thickness;
  ASSERT_LT(fine.dt, 0.75 * coarse.dt); // the finer mesh steps faster, or the test shows nothing
  // the rate effect is at work: the factor has risen well above 1 (up to 2e3/s x about
  // 100 us) but stays below its target, so the limiter decides the peak
  EXPECT_GT(coarse.force, 1.1 * static_peak);
  EXPECT_LT(coarse.force, 1.5 * static_peak);
  EXPECT_NEAR(fine.force / coarse.force, 1.0, 0.015)
    << "peak force " << coarse.force << " N (h = 10 mm, dt = " << coarse.dt << " s), "
    << fine.force << " N (h = 5 mm, dt = " << fine.dt << " s); static " << static_peak << " N";
}
