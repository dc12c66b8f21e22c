#pragma once
// Shared by rebar_beam_test.cc, rebar_beam_flexure_test.cc and rebar_beam_paper_model_test.cc: a Toronto beam
// (tests/scenes/saatci_static) loaded slowly at midspan, and the figures compared with
// the hand section analysis of doc/verification_rebar.md section 3.
#include <rc_fdem/app/model.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "scene_fixture.h"

namespace rc_fdem::test_support
{
  /// benchmarks/saatci_static/hand_analysis.py SPECIMEN: loads P of the whole beam, midspan
  /// point load [N], and the midspan deflection of the fully cracked section at P_y,
  /// P_y L^3 / (48 E_c I_cr) [m]. The specimens differ only in their concrete here.
  struct HandAnalysis
  {
    double cracking, yield, capacity, yield_deflection;
  };
  constexpr HandAnalysis hand_ss2a{6.840309e+04, 2.755430e+05, 2.819602e+05, 7.155525e-03};
  constexpr HandAnalysis hand_ss3a{6.451750e+04, 2.750856e+05, 2.818483e+05, 7.197682e-03};
  constexpr double yield_strain = 464e6 / 195e9, hardening_onset = 0.01;

  struct BeamResult
  {
    double cracking = -1.0, crack_x = 0.0, crack_y = 0.0, yield = -1.0, capacity = 0.0;
    double yield_deflection = 0.0; // midspan deflection at the first yield of the bottom bars
    double capacity_deflection = 0.0, strain_at_capacity = 0.0, worst_residual = 0.0;
    double final_load = 0.0, final_deflection = 0.0, final_strain = 0.0; // over the last 5 ms
    double plate_load_at_capacity = 0.0; // the load itself (2 x the plate reaction) there
    // every load above is the largest bending moment as a midspan point load, 4 M / L
  };

  /// The largest bending moment of the half beam as a midspan point load P = 4 M / L, from
  /// statics: support reaction R = the sum of the plate nodes' loads f_i at x_i (support at
  /// x = 0), M(x) = R x - sum over x_i < x of f_i (x - x_i), largest at a loaded node. The
  /// load plate is held flat, so its load is not uniform: its middle holds the beam back and
  /// the largest moment is near the plate's edge, about 10 % below P L / 4.
  inline double
  largest_moment_as_point_load(const app::Model &m, const loading::Constraint &plate)
  {
    std::vector<std::pair<double, double>> loads; // (x, f) per node, f downwards on the beam
    for (const unsigned int i : plate.nodes)
      loads.emplace_back(m.mesh.reference_x[i], m.state.fy[i]);
    std::sort(loads.begin(), loads.end());
    double reaction = 0.0;
    for (const auto &l : loads)
      reaction += l.second;
    double largest = 0.0, left_force = 0.0, left_moment = 0.0; // sums of f_i and f_i x_i left of x
    for (const auto &[x, f] : loads)
      {
        largest = std::max(largest, reaction * x - (left_force * x - left_moment));
        left_force += f, left_moment += f * x;
      }
    return 4.0 * largest / 3.0; // L = 3 m
  }

  /// The deflection at first yield over the fully cracked section's at the same load,
  /// P L^3 / (48 E_c I_cr): below 1 by the concrete between the cracks (tension
  /// stiffening), above by the slip at the cracks; far above when the cracks pull out too much.
  inline double
  cracked_section_ratio(const BeamResult &r, const HandAnalysis &hand)
  {
    return r.yield_deflection / (hand.yield_deflection * r.yield / hand.yield);
  }

  /// Runs the scene with every pass the application would build (bars, contact).
  inline BeamResult
  load_beam(const std::string &scene_name, HandAnalysis hand)
  {
    // RC_FDEM_BEAM_HAND="P_cr P_y P_n delta_y" [N, m]: another specimen's hand analysis (benchmarks)
    if (const char *other_hand = std::getenv("RC_FDEM_BEAM_HAND"))
      {
        EXPECT_EQ(std::sscanf(other_hand, "%lf %lf %lf %lf", &hand.cracking, &hand.yield, &hand.capacity,
                            &hand.yield_deflection),
                4);
      }
    const auto scene_file = std::filesystem::path(__FILE__).parent_path().parent_path() / "scenes" /
                            "saatci_static" / scene_name;
    // RC_FDEM_BEAM_SCENE: another scene of the same beam (experiments, benchmarks)
    const char *other = std::getenv("RC_FDEM_BEAM_SCENE");
    const auto  scene = app::read_scene(other ? std::string(other) : scene_file.string());
    auto m = app::build_model(scene);
    EXPECT_TRUE(m.rebar != nullptr || m.bonded_bars != nullptr);
    std::vector<ForcePass *> passes;
    ExplicitSolver solver(test_support::full_solver_parts(m, passes),
                          scene.time.safety_factor * m.critical.dt_critical, 1);
    const auto &load = m.constraints.at(2); // support, symmetry, load
    // the largest strain of the bottom bars (line 0) at an open crack (embedded bars),
    // or of their segments (bars on their own nodes)
    const auto bottom_bar_strain = [&m]() {
      double largest = 0.0;
      if (m.rebar)
        {
          const auto &B = m.rebar->bar_joints;
          for (unsigned int j = 0; j < B.n; ++j)
            if (B.bar[j] == 0 && B.status[j] != rebar::BarJointStatus::bonded)
              largest = std::max(largest, B.steel[j].strain);
        }
      if (m.bonded_bars)
        {
          const auto &S = m.bonded_bars->segments;
          for (unsigned int k = 0; k < S.n; ++k)
            if (S.bar[k] == 0)
              largest = std::max(largest, S.steel[k].strain);
        }
      return largest;
    };

    BeamResult r;
    std::vector<double> time, force, moment_load, deflection, bottom_strain;
    energy::EnergyLedger ledger;
    while (solver.time() < scene.time.end_time)
      {
        ledger           = solver.step_with_energy();
        r.worst_residual = std::max(r.worst_residual, ledger.relative_residual());
        double rx, ry;
        load.reaction(m.state, rx, ry);
        time.push_back(ledger.time);
        // the half model carries half the load; as a midspan point load with the same
        // largest bending moment, which is what the hand section analysis gives
        force.push_back(-2.0 * ry);
        moment_load.push_back(largest_moment_as_point_load(m, load));
        deflection.push_back(-m.probes.at(1).value(m.mesh, m.state, m.constraints));
        // cracking: the first concrete joint that softens
        if (r.cracking < 0.0)
          {
            const auto &g = m.fracture_groups[0];
            for (unsigned int j = 0; j < g.joints.n_joints && r.cracking < 0.0; ++j)
              if (g.points[2 * j].law.damage > 0.0 || g.points[2 * j + 1].law.damage > 0.0)
                {
                  r.cracking = moment_load.back();
                  r.crack_x  = 0.5 * (m.mesh.reference_x[g.joints.node_a0[j]] + m.mesh.reference_x[g.joints.node_a1[j]]);
                  r.crack_y  = 0.5 * (m.mesh.reference_y[g.joints.node_a0[j]] + m.mesh.reference_y[g.joints.node_a1[j]]);
                }
          }
        // the bottom bars (line 0): largest strain at an open crack, first yield
        const double largest_bottom = bottom_bar_strain();
        bottom_strain.push_back(largest_bottom);
        if (r.yield < 0.0 && largest_bottom >= yield_strain)
          r.yield = moment_load.back(), r.yield_deflection = deflection.back();
        for (int k = 0; k < 19; ++k)
          solver.step();
      }
    // capacity: the largest moving median over 5 ms (the load still rings a little),
    // up to the end of the yield plateau of the bottom bars (the hand analysis has no
    // hardening)
    const unsigned int window = std::max<long>(3, std::lround(5e-3 / (time[1] - time[0])));
    for (unsigned int i = 0; i + window <= force.size(); ++i)
      {
        if (bottom_strain[i + window / 2] > hardening_onset + 2e-3)
          break;
        std::vector<double> part(moment_load.begin() + i, moment_load.begin() + i + window);
        std::nth_element(part.begin(), part.begin() + window / 2, part.end());
        if (part[window / 2] > r.capacity)
          r.capacity = part[window / 2], r.capacity_deflection = deflection[i + window / 2],
          r.plate_load_at_capacity = force[i + window / 2],
          r.strain_at_capacity = *std::max_element(bottom_strain.begin(), bottom_strain.begin() + i + window);
      }
    {
      std::vector<double> last(moment_load.end() - window, moment_load.end());
      std::nth_element(last.begin(), last.begin() + window / 2, last.end());
      r.final_load       = last[window / 2];
      r.final_deflection = deflection.back();
      r.final_strain     = *std::max_element(bottom_strain.end() - window, bottom_strain.end());
    }
    std::printf("beam %s: loads as 4 M_max / L (the largest bending moment as a midspan point load)\n",
                scene_name.c_str());
    std::printf("beam %s: cracking %.4e N at (%.3f, %.3f), hand %.4e N (%+.2f %%)\n", scene_name.c_str(),
                r.cracking, r.crack_x, r.crack_y, hand.cracking, 100.0 * (r.cracking / hand.cracking - 1.0));
    if (r.yield > 0.0)
      std::printf("beam %s: first yield of the bottom bars %.4e N, hand %.4e N (%+.2f %%), at %.2f mm "
                  "= %.3f times the fully cracked section's deflection at that load\n",
                  scene_name.c_str(), r.yield, hand.yield, 100.0 * (r.yield / hand.yield - 1.0),
                  1e3 * r.yield_deflection, cracked_section_ratio(r, hand));
    else
      std::printf("beam %s: the bottom bars do not yield; their largest crack strain up to the "
                  "capacity is %.4e = %.3f eps_y\n",
                  scene_name.c_str(), r.strain_at_capacity, r.strain_at_capacity / yield_strain);
    std::printf("beam %s: capacity %.4e N at %.2f mm, hand %.4e N (%+.2f %%), plate load there "
                "%.4e N; largest relative residual %.3e\n",
                scene_name.c_str(), r.capacity, 1e3 * r.capacity_deflection, hand.capacity,
                100.0 * (r.capacity / hand.capacity - 1.0), r.plate_load_at_capacity, r.worst_residual);
    std::printf("beam %s: at the end, %.2f mm: load %.4e N (%.3f of the capacity), bottom bars "
                "%.3f eps_y at a crack\n",
                scene_name.c_str(), 1e3 * r.final_deflection, r.final_load, r.final_load / r.capacity,
                r.final_strain / yield_strain);
    return r;
  }
  /// What every beam case asserts: the first crack flexural (middle third, bottom),
  /// cracking and capacity within `tolerance` of the hand analysis (issue 5 asks 15 %), the
  /// ledger balanced.
  inline void
  expect_flexural_cracking_and_capacity(const BeamResult &r, const HandAnalysis &hand,
                                        const double tolerance = 0.15)
  {
    EXPECT_NEAR(r.cracking / hand.cracking, 1.0, tolerance);
    EXPECT_GT(r.crack_x, 1.0);
    EXPECT_LT(r.crack_y, 0.1);
    EXPECT_NEAR(r.capacity / hand.capacity, 1.0, tolerance);
    EXPECT_LT(r.worst_residual, 0.01);
  }

  /// A flexural failure: the bottom bars yield within `tolerance` of the hand analysis and
  /// the beam keeps its load while they strain past yield (a shear failure drops it).
  inline void
  expect_flexural_yield(const BeamResult &r, const HandAnalysis &hand, const double tolerance = 0.15)
  {
    ASSERT_GT(r.yield, 0.0) << "the bottom bars do not yield";
    EXPECT_NEAR(r.yield / hand.yield, 1.0, tolerance);
    EXPECT_GT(r.final_strain, 3.0 * yield_strain);
    EXPECT_GT(r.final_load, 0.95 * r.capacity);
  }
} // namespace rc_fdem::test_support

