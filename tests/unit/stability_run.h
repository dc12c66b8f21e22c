#pragma once
// Shared by the hard-case tests (stability_*_test.cc, doc/verification_stability.md): a
// run of a whole model through every pass the application builds, checked every few
// steps for a finite state, inverted triangles, the fastest node and the energy
// residual; and the count of the pieces the concrete has broken into.

#include <gtest/gtest.h>

#include <rc_fdem/time/failure_diagnosis.h>

#include "scene_fixture.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include <string>

namespace rc_fdem::test_support
{
  struct CheckedRun
  {
    double               max_residual = 0.0; // largest relative energy residual seen
    double               fastest      = 0.0; // largest nodal speed seen, m/s
    unsigned int         inverted     = 0;   // largest count of inverted triangles seen
    energy::EnergyLedger first, last;
    unsigned long        steps  = 0;
    bool                 finite = true;
  };

  /**
   * Runs the model to `end_time` at `safety` x dt_critical, checking every `every`
   * steps; `on_check(solver, ledger)` is called on each checked step (after the checks).
   */
  template <class OnCheck>
  CheckedRun
  run_checked(app::Model &m, const double end_time, const double safety, const unsigned int every,
              const unsigned int threads, OnCheck &&on_check)
  {
    std::vector<ForcePass *> passes;
    ExplicitSolver solver(full_solver_parts(m, passes), safety * m.critical.dt_critical, threads);
    CheckedRun r;
    const auto n = static_cast<unsigned long>(std::ceil(end_time / solver.time_step()));
    for (unsigned long s = 0; s < n; ++s)
      {
        if (s % every != 0 && s + 1 != n)
          {
            solver.step();
            continue;
          }
        const energy::EnergyLedger ledger = solver.step_with_energy();
        if (s == 0)
          r.first = ledger;
        r.last = ledger;
        const StateExtremes x = solver.state_extremes();
        r.fastest             = std::max(r.fastest, x.largest_speed);
        r.inverted            = std::max(r.inverted, x.n_inverted);
        if (!std::isfinite(ledger.residual()) || !std::isfinite(x.largest_speed))
          {
            ADD_FAILURE() << "not finite at t = " << ledger.time << solver.failure_site();
            r.finite = false;
            break;
          }
        r.max_residual = std::max(r.max_residual, ledger.relative_residual());
        on_check(solver, ledger);
      }
    r.steps = solver.n_steps();
    return r;
  }

  inline CheckedRun
  run_checked(app::Model &m, const double end_time, const double safety,
              const unsigned int every = 50, const unsigned int threads = 1)
  {
    return run_checked(m, end_time, safety, every, threads,
                       [](const ExplicitSolver &, const energy::EnergyLedger &) {});
  }

  inline void
  expect_sound(const CheckedRun &r, const double residual_bound, const double speed_bound)
  {
    EXPECT_TRUE(r.finite);
    EXPECT_LT(r.max_residual, residual_bound);
    EXPECT_EQ(r.inverted, 0u);
    EXPECT_LT(r.fastest, speed_bound);
  }

  /**
   * The piece each triangle belongs to: triangles are joined by every elastic joint and
   * by every live concrete joint not broken at both points (a joint broken at both
   * points but still closed holds nothing in tension). Pieces are numbered by their
   * smallest triangle; the count is the number of distinct values.
   */
  inline std::vector<unsigned int>
  piece_of_triangle(const app::Model &m)
  {
    const unsigned int        n = m.mesh.n_triangles;
    std::vector<unsigned int> parent(n);
    std::iota(parent.begin(), parent.end(), 0u);
    auto root = [&](unsigned int t) {
      while (parent[t] != t)
        t = parent[t] = parent[parent[t]];
      return t;
    };
    auto join = [&](const unsigned int node_a, const unsigned int node_b) {
      const unsigned int a = root(node_a % n), b = root(node_b % n); // node = corner n + triangle
      parent[std::max(a, b)] = std::min(a, b);
    };
    for (unsigned int j = 0; j < m.joints.n_joints; ++j)
      join(m.joints.node_a0[j], m.joints.node_b0[j]);
    for (const auto &g : m.fracture_groups)
      for (unsigned int j = 0; j < g.joints.n_joints; ++j)
        if (!(joints::is_broken(g.points[2 * j].law) && joints::is_broken(g.points[2 * j + 1].law)))
          join(g.joints.node_a0[j], g.joints.node_b0[j]);
    std::vector<unsigned int> piece(n);
    for (unsigned int t = 0; t < n; ++t)
      piece[t] = root(t);
    return piece;
  }

  /** Pieces of body `body` with at least `min_triangles` triangles. */
  inline unsigned int
  count_pieces(const app::Model &m, const unsigned int body, const unsigned int min_triangles = 1)
  {
    const auto                piece = piece_of_triangle(m);
    std::vector<unsigned int> size(piece.size(), 0);
    for (unsigned int t = 0; t < piece.size(); ++t)
      if (m.mesh.triangle_body[t] == body)
        ++size[piece[t]];
    return static_cast<unsigned int>(
      std::count_if(size.begin(), size.end(), [&](const unsigned int s) { return s >= min_triangles && s > 0; }));
  }

  /** Broken concrete joints: removed from the loop plus live ones broken at both points. */
  inline unsigned int
  count_broken_joints(const app::Model &m)
  {
    unsigned int broken = 0;
    for (const auto &g : m.fracture_groups)
      {
        broken += g.broken.size();
        for (unsigned int j = 0; j < g.joints.n_joints; ++j)
          broken += joints::is_broken(g.points[2 * j].law) && joints::is_broken(g.points[2 * j + 1].law);
      }
    return broken;
  }

  /**
   * The fracturing concrete of the stability cases (rate effect on), as a scene's
   * 'Material concrete' subsection; `extra` goes before its end (more entries).
   */
  inline std::string
  fracturing_concrete(const std::string &extra = "")
  {
    return R"(
subsection Material concrete
  set Density                 = 2400
  set Young's modulus         = 30e9
  set Poisson's ratio         = 0.2
  set Fracture                = true
  set Tensile strength        = 3e6
  set Cohesion                = 6e6
  set Fracture energy mode I  = 60
  set Fracture energy mode II = 300
  set Strain rate effect      = true
  set Maximum strength factor = 1.5
)" + extra + "end\n";
  }
} // namespace rc_fdem::test_support
