// The element-by-element time-step bound against the exact limit of small scenes: the
// global stiffness K and viscosity C are assembled by finite differences of the force
// passes, and the exact limit is the largest dt with M - dt/2 C - dt^2/4 K positive
// definite (doc/theory/time_integration.md). The bound must lie below it, within 20 %,
// and above the per-node row-sum bound; the solver must be stable just below the exact
// limit and unstable just above it.
// ctest-labels: unit verification
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "scene_fixture.h"

using namespace rc_fdem;

namespace
{
  std::string
  block_scene(const double viscosity, const bool with_bar)
  {
    std::ostringstream s;
    s << "set Name = block\nset Materials = concrete\nset Bodies = block\n"
      << (with_bar ? "set Steels = steel\nset Bars = bar\n" : "")
      << "subsection Model\n set Thickness = 0.05\nend\n"
         "subsection Material concrete\n set Young's modulus = 30e9\n set Poisson's ratio = 0.2\n"
         " set Density = 2400\n set Viscous damping = "
      << viscosity
      << "\nend\n"
         "subsection Body block\n set Material = concrete\n set Upper right corner = 0.04, 0.02\n"
         " set Element size = 0.005\nend\n";
    if (with_bar)
      s << "subsection Steel steel\n set Elastic modulus = 200e9\n set Yield stress = 460e6\n"
           " set Ultimate stress = 620e6\n set Hardening onset strain = 0.008\n"
           " set Ultimate strain = 0.02\nend\n"
           "subsection Bar bar\n set Steel = steel\n set Start point = 0.0013, 0.0071\n"
           " set End point = 0.0387, 0.0082\n set Bar diameter = 0.008\nend\n";
    return s.str();
  }

  struct Limits
  {
    double bound, row_sum, exact;
  };

  // Largest dt with A = M - dt/2 C - dt^2/4 K positive definite, dense Cholesky and bisection.
  double
  exact_limit(const std::vector<double> &M, const std::vector<double> &K, const std::vector<double> &C,
              const unsigned int n, double hi)
  {
    auto positive_definite = [&](const double dt) {
      std::vector<double> L(n * n, 0.0);
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int j = 0; j <= i; ++j)
          {
            double s = (i == j ? M[i] : 0.0) - 0.5 * dt * C[i * n + j] - 0.25 * dt * dt * K[i * n + j];
            for (unsigned int p = 0; p < j; ++p)
              s -= L[i * n + p] * L[j * n + p];
            if (i == j)
              {
                if (!(s > 0.0))
                  return false;
                L[i * n + i] = std::sqrt(s);
              }
            else
              L[i * n + j] = s / L[j * n + j];
          }
      return true;
    };
    double lo = 0.0;
    while (positive_definite(hi))
      lo = hi, hi *= 2.0;
    for (int k = 0; k < 50; ++k)
      {
        const double mid = 0.5 * (lo + hi);
        (positive_definite(mid) ? lo : hi) = mid;
      }
    return lo;
  }

  Limits
  limits(app::Model &m)
  {
    auto              &s = m.state;
    const unsigned int n = 2 * s.n_nodes();
    std::vector<double> M(n), K(n * n), C(n * n);
    std::vector<ForcePass *> passes;
    const double        eps_x = 1e-10, eps_v = 1e-6;
    // column j of K: the force of a displacement eps_x of dof j; of C: of a velocity eps_v
    for (const bool viscous : {false, true})
      for (unsigned int j = 0; j < n; ++j)
        {
          for (unsigned int i = 0; i < s.n_nodes(); ++i)
            s.x[i] = m.mesh.reference_x[i], s.y[i] = m.mesh.reference_y[i], s.vx[i] = s.vy[i] = 0.0;
          const double eps = viscous ? eps_v : eps_x;
          (j % 2 ? (viscous ? s.vy : s.y) : (viscous ? s.vx : s.x))[j / 2] += eps;
          ExplicitSolver probe(test_support::full_solver_parts(m, passes), 1e-300, 1);
          probe.step();
          for (unsigned int i = 0; i < n; ++i)
            (viscous ? C : K)[i * n + j] = -(i % 2 ? s.fy : s.fx)[i / 2] / eps;
        }
    for (unsigned int i = 0; i < n; ++i)
      {
        M[i] = s.mass[i / 2];
        for (unsigned int j = 0; j < i; ++j)
          for (auto *A : {&K, &C})
            (*A)[i * n + j] = (*A)[j * n + i] = 0.5 * ((*A)[i * n + j] + (*A)[j * n + i]);
      }
    return {m.critical.dt_critical, m.critical.dt_row_sum, exact_limit(M, K, C, n, m.critical.dt_row_sum)};
  }

  // Largest |v| after `steps` steps at dt from a small rough velocity field, over its start.
  double
  growth(const std::string &scene, const double dt, const unsigned int steps)
  {
    auto m = test_support::model_from_text(scene, "block_run");
    auto &s = m.state;
    double start = 0.0;
    for (unsigned int i = 0; i < s.n_nodes(); ++i)
      {
        s.vx[i] = 1e-3 * std::sin(1.7 * i + 0.3), s.vy[i] = 1e-3 * std::cos(2.3 * i);
        start   = std::max(start, std::hypot(s.vx[i], s.vy[i]));
      }
    std::vector<ForcePass *> passes;
    ExplicitSolver           solver(test_support::full_solver_parts(m, passes), dt, 1);
    for (unsigned int k = 0; k < steps; ++k)
      solver.step();
    double largest = 0.0;
    for (unsigned int i = 0; i < s.n_nodes(); ++i)
      {
        const double v = std::hypot(s.vx[i], s.vy[i]);
        if (!(v <= largest)) // NaN too
          largest = std::isfinite(v) ? v : 1e300;
      }
    return largest / start;
  }

  void
  check(const char *name, const double viscosity, const bool with_bar)
  {
    const std::string scene = block_scene(viscosity, with_bar);
    auto              m     = test_support::model_from_text(scene, "block");
    const Limits      l     = limits(m);
    const double below = growth(scene, 0.98 * l.exact, 4000), above = growth(scene, 1.03 * l.exact, 4000);
    std::printf("%s: row-sum bound %.4e s, element bound %.4e s, exact %.4e s (bound / exact %.3f, "
                "row sum / exact %.3f); |v| grows x%.3g at 0.98 of the exact limit, x%.3g at 1.03\n",
                name, l.row_sum, l.bound, l.exact, l.bound / l.exact, l.row_sum / l.exact, below, above);
    EXPECT_GE(l.bound, l.row_sum);
    EXPECT_LE(l.bound, l.exact * (1.0 + 1e-6));
    EXPECT_GE(l.bound, 0.8 * l.exact);
    EXPECT_LT(below, 10.0);
    EXPECT_GT(above, 1e3);
  }
} // namespace

TEST(CriticalTimeStep, ElasticBlockBelowTheExactLimit)
{
  check("elastic block", 0.0, false);
}

TEST(CriticalTimeStep, ViscousBlockBelowTheExactLimit)
{
  // 2e4 Pa s: the viscous term takes more than half of the row-sum bound of a 5 mm triangle
  check("viscous block", 2e4, false);
}

TEST(CriticalTimeStep, ReinforcedBlockBelowTheExactLimit)
{
  check("reinforced block", 0.0, true);
}
