#pragma once
// The fast impacts of the hard-case suite (stability_impact_*_test.cc,
// doc/verification_stability.md 4): SS2a's 211 kg drop-weight at 20 or 50 m/s on the coarse
// (50 mm) beam, tests/scenes/hard_fast_ss2a_<speed>ms (benchmarks/hard_cases/make_coarse_scenes.sh),
// run on two threads through every pass the application builds.

#include "stability_run.h"

#include <cstdio>
#include <filesystem>
#include <string>

namespace rc_fdem::test_support
{
  struct FastImpact
  {
    CheckedRun   run;
    double       impact_speed = 0.0;         // m/s
    double       weight_speed_end = 0.0;     // mean vertical velocity of the weight at the end, m/s (+ up)
    double       weight_lowest = 0.0;        // lowest node of the weight at the end, m
    double       peak_deflection = 0.0;      // largest downward displacement of the beam's bottom at midspan, m
    unsigned int broken = 0, pieces_under_plate = 0;
    unsigned int broken_under_plate = 0;     // of the broken joints, those within 0.3 m of midspan
  };

  inline unsigned int
  body_index(const app::Scene &scene, const std::string &name)
  {
    for (unsigned int b = 0; b < scene.bodies.size(); ++b)
      if (scene.bodies[b].name == name)
        return b;
    ADD_FAILURE() << "no body " << name;
    return 0;
  }

  inline FastImpact
  run_fast_impact(const unsigned int speed)
  {
    const auto file = std::filesystem::path(__FILE__).parent_path().parent_path() / "scenes" /
                      ("hard_fast_ss2a_" + std::to_string(speed) + "ms") / "scene.prm";
    const app::Scene scene = app::read_scene(file.string());
    app::Model       m     = app::build_model(scene, 2);
    const unsigned int weight = body_index(scene, "weight"), beam = body_index(scene, "beam");
    const unsigned int n      = m.mesh.n_triangles;
    // the beam's bottom node nearest midspan (the scene's probe)
    unsigned int midspan = 0;
    for (unsigned int i = 0; i < m.mesh.n_nodes(); ++i)
      if (m.mesh.triangle_body[i % n] == beam &&
          std::hypot(m.mesh.reference_x[i], m.mesh.reference_y[i]) <
            std::hypot(m.mesh.reference_x[midspan], m.mesh.reference_y[midspan]))
        midspan = i;
    FastImpact f;
    f.impact_speed = speed;
    f.run = run_checked(m, scene.time.end_time, scene.time.safety_factor, 50, 2,
                        [&](const ExplicitSolver &, const energy::EnergyLedger &ledger) {
                          f.peak_deflection = std::max(f.peak_deflection, m.mesh.reference_y[midspan] - m.state.y[midspan]);
                          if (std::getenv("RC_FDEM_TRACE"))
                            std::printf("t %.4e kinetic %.4e residual %.3e fracture %.4e broken %u\n", ledger.time,
                                        ledger.kinetic, ledger.relative_residual(), ledger.fracture,
                                        count_broken_joints(m));
                        });
    double momentum = 0.0, mass = 0.0;
    f.weight_lowest = 1e30;
    for (unsigned int i = 0; i < m.mesh.n_nodes(); ++i)
      if (m.mesh.triangle_body[i % n] == weight)
        {
          momentum += m.state.mass[i] * m.state.vy[i], mass += m.state.mass[i];
          f.weight_lowest = std::min(f.weight_lowest, m.state.y[i]);
        }
    f.weight_speed_end = momentum / mass;
    f.broken           = count_broken_joints(m);
    for (const auto &g : m.fracture_groups)
      for (const auto &b : g.broken)
        f.broken_under_plate += std::abs(m.mesh.reference_x[b.node_a0] + m.mesh.reference_x[b.node_a1]) < 0.6;
    // pieces of the beam with a triangle within 0.3 m of midspan
    const auto piece = piece_of_triangle(m);
    std::vector<char> seen(n, 0);
    for (unsigned int t = 0; t < n; ++t)
      if (m.mesh.triangle_body[t] == beam && std::abs(m.mesh.reference_x[t]) < 0.3 && !seen[piece[t]])
        seen[piece[t]] = 1, ++f.pieces_under_plate;
    std::printf("impact at %u m/s: %lu steps, largest relative residual %.3e, fastest node %.1f m/s, "
                "%u inverted; %u broken joints (%u removed within 0.3 m of midspan), %u pieces under the "
                "plate; peak midspan deflection %.1f mm; weight at the end: %.2f m/s, lowest node at y = %.3f m\n",
                speed, f.run.steps, f.run.max_residual, f.run.fastest, f.run.inverted, f.broken,
                f.broken_under_plate, f.pieces_under_plate, 1e3 * f.peak_deflection, f.weight_speed_end,
                f.weight_lowest);
    return f;
  }
} // namespace rc_fdem::test_support
