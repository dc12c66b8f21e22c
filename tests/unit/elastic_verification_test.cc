// Verification of the elastic model against known answers (doc/verification.md):
// bar wave, beam frequency under refinement, energy conservation, viscous
// dissipation, spinning body, stable time step.
// ctest-labels: elastic verification
#include <rc_fdem/bulk/triangle_kernel.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "scene_fixture.h"

using namespace rc_fdem;

namespace
{
  // Simply supported beam (supports at mid-height of the end sections), initial
  // velocity in the shape of the first mode.
  std::string
  beam_scene(const double element_size, const double viscosity = 0.0, const double v0 = 0.05)
  {
    std::ostringstream s;
    s << "set Name = beam\nset Materials = concrete\nset Bodies = beam\n"
         "set Constraints = left, right\n"
         "subsection Model\n set Thickness = 0.25\nend\n"
         "subsection Material concrete\n set Young's modulus = 30e9\n set Poisson's ratio = 0.2\n"
         " set Density = 2400\n set Joint normal penalty = 3e12\n set Viscous damping = "
      << viscosity << "\nend\n"
      << "subsection Body beam\n set Material = concrete\n set Upper right corner = 2.0, 0.2\n"
         " set Element size = "
      << element_size << "\n set Initial velocity = 0; -" << v0 << "*sin(pi*x/2.0)\nend\n"
      << "subsection Constraint left\n set Selector = nearest vertex\n set Point = 0, 0.1\nend\n"
         "subsection Constraint right\n set Selector = nearest vertex\n set Point = 2.0, 0.1\n"
         " set Directions = y\nend\n";
    return s.str();
  }

  // Timoshenko's first frequency of a simply supported beam (rotary inertia and
  // shear, kappa = 5/6), in the usual first-order form.
  double
  timoshenko_period(const double L, const double H, const double E, const double nu, const double rho)
  {
    const double omega_eb = std::pow(M_PI / L, 2) * std::sqrt(E * H * H / (12.0 * rho));
    const double r2       = H * H / 12.0;
    const double G        = E / (2.0 * (1.0 + nu));
    const double factor   = 1.0 + std::pow(M_PI / L, 2) * r2 * (1.0 + E / (5.0 / 6.0 * G));
    return 2.0 * M_PI / (omega_eb / std::sqrt(factor));
  }

  double
  mean_midspan_deflection(const app::Model &m)
  {
    double       sum = 0.0;
    unsigned int n   = 0;
    for (unsigned int i = 0; i < m.state.n_nodes(); ++i)
      if (std::abs(m.mesh.reference_x[i] - 1.0) < 1e-9 && std::abs(m.mesh.reference_y[i] - 0.1) < 1e-9)
        sum += m.state.y[i] - m.mesh.reference_y[i], ++n;
    return sum / n;
  }

  // Period from the 1st and 3rd zero crossing of the midspan deflection.
  double
  measured_period(const double element_size)
  {
    auto           m = test_support::model_from_text(beam_scene(element_size), "beam_period");
    const double   dt = 0.9 * m.critical.dt_critical;
    ExplicitSolver solver(test_support::solver_parts(m), dt, 2);
    std::vector<double> crossings;
    double previous = 0.0;
    solver.step();
    previous = mean_midspan_deflection(m);
    while (crossings.size() < 3 && solver.time() < 0.05)
      {
        solver.step();
        const double u = mean_midspan_deflection(m);
        if ((u > 0.0) != (previous > 0.0))
          crossings.push_back(solver.time() - dt * u / (u - previous));
        previous = u;
      }
    EXPECT_EQ(crossings.size(), 3u);
    return crossings[2] - crossings[0];
  }
} // namespace

TEST(ElasticVerification, BarWaveStressAndSpeed)
{
  // Bar with nu = 0 struck at x = 0 with v0: sigma = -rho c v0 behind a front at c t.
  const double E = 1e9, rho = 1000.0, v0 = 0.5, c = std::sqrt(E / rho);
  auto m = test_support::model_from_text(
    "set Name = bar\nset Materials = m\nset Bodies = bar\nset Constraints = struck\n"
    "subsection Model\n set Thickness = 0.1\nend\n"
    "subsection Material m\n set Young's modulus = 1e9\n set Poisson's ratio = 0\n"
    " set Density = 1000\n set Joint normal penalty = 1e11\nend\n"
    "subsection Body bar\n set Material = m\n set Upper right corner = 1.0, 0.05\n"
    " set Element size = 0.0125\nend\n"
    "subsection Constraint struck\n set Box lower corner = -1e-9, -1\n"
    " set Box upper corner = 1e-9, 1\n set Directions = x\n set Velocity = 0.5, 0\nend\n",
    "bar_wave");
  const double   t_end = 0.6e-3;
  const double   dt    = 0.9 * m.critical.dt_critical;
  ExplicitSolver solver(test_support::solver_parts(m), dt, 2);
  while (solver.time() < t_end - 0.5 * dt)
    solver.step();

  std::vector<double> sxx, syy, sxy;
  bulk::cauchy_stress(m.triangles, m.state, sxx, syy, sxy);
  const unsigned int n = m.mesh.n_triangles;
  // Mean stress over the loaded part, and the front where it reaches half of it.
  double plateau = 0.0;
  unsigned int count = 0;
  std::vector<double> column_stress(80, 0.0);
  std::vector<unsigned int> column_count(80, 0);
  for (unsigned int e = 0; e < n; ++e)
    {
      const double xc = (m.mesh.reference_x[e] + m.mesh.reference_x[n + e] + m.mesh.reference_x[2 * n + e]) / 3.0;
      if (xc > 0.1 && xc < 0.45)
        plateau += sxx[e], ++count;
      const unsigned int column = std::min(79u, static_cast<unsigned int>(xc / 0.0125));
      column_stress[column] += sxx[e], ++column_count[column];
    }
  plateau /= count;
  const double expected = -rho * c * v0;
  std::printf("bar wave: plateau stress %.6g Pa, expected %.6g Pa (error %.3f %%)\n", plateau,
              expected, 100.0 * (plateau / expected - 1.0));
  EXPECT_NEAR(plateau / expected, 1.0, 0.02);

  double front = 0.0;
  for (unsigned int k = 1; k < 80; ++k)
    {
      const double s0 = column_stress[k - 1] / column_count[k - 1];
      const double s1 = column_stress[k] / column_count[k];
      if (s0 < 0.5 * expected && s1 >= 0.5 * expected)
        {
          front = 0.0125 * (k - 0.5 + (0.5 * expected - s0) / (s1 - s0));
          break;
        }
    }
  std::printf("bar wave: front at %.5f m, expected c t = %.5f m\n", front, c * t_end);
  EXPECT_NEAR(front, c * t_end, 2.0 * 0.0125);
}

TEST(ElasticVerification, BeamFrequencyConvergesUnderRefinement)
{
  const double expected = timoshenko_period(2.0, 0.2, 30e9, 0.2, 2400.0);
  std::vector<double> errors;
  for (const double h : {0.1, 0.05, 0.025})
    {
      const double T = measured_period(h);
      errors.push_back(T / expected - 1.0);
      std::printf("beam: element %.4f m: period %.6f ms, Timoshenko %.6f ms, error %+.3f %%\n", h,
                  1e3 * T, 1e3 * expected, 100.0 * errors.back());
    }
  EXPECT_GT(std::abs(errors[0]), std::abs(errors[1]));
  EXPECT_GT(std::abs(errors[1]), std::abs(errors[2]));
  EXPECT_LT(std::abs(errors[2]), 0.02);
}

TEST(ElasticVerification, UndampedEnergyIsConservedOverManyPeriods)
{
  auto           m  = test_support::model_from_text(beam_scene(0.05), "beam_energy");
  const double   dt = 0.9 * m.critical.dt_critical;
  ExplicitSolver solver(test_support::solver_parts(m), dt, 2);
  double         worst = 0.0, initial = 0.0;
  while (solver.time() < 5 * 0.0125)
    {
      const auto ledger = solver.step_with_energy();
      initial           = ledger.initial;
      worst = std::max(worst, std::abs(ledger.kinetic + ledger.strain + ledger.bond - ledger.initial));
      for (int k = 0; k < 20; ++k)
        solver.step();
    }
  std::printf("beam: largest drift of the total energy over 5 periods: %.3e of %.4g J\n",
              worst / initial, initial);
  EXPECT_LT(worst / initial, 1e-3);
}

TEST(ElasticVerification, ViscousDissipationClosesTheEnergyBalance)
{
  auto           m  = test_support::model_from_text(beam_scene(0.05, 1e6), "beam_damped");
  const double   dt = 0.9 * m.critical.dt_critical;
  ExplicitSolver solver(test_support::solver_parts(m), dt, 2);
  energy::EnergyLedger ledger;
  double         worst = 0.0;
  while (solver.time() < 2 * 0.0125)
    {
      ledger = solver.step_with_energy();
      worst  = std::max(worst, std::abs(ledger.residual()) / ledger.initial);
      for (int k = 0; k < 20; ++k)
        solver.step();
    }
  std::printf("damped beam: dissipated %.4f of the initial energy, largest residual %.3e\n",
              ledger.viscous / ledger.initial, worst);
  EXPECT_GT(ledger.viscous / ledger.initial, 0.1); // measured 0.23
  EXPECT_LT(worst, 1e-3);
}

TEST(ElasticVerification, SpinningBodyStaysUnstressedAndKeepsItsEnergy)
{
  // A quarter turn at 20 rad/s, with viscous damping on: a non-objective model
  // would build stresses ~ E x angle and dissipate the spin.
  const double omega = 20.0;
  auto m = test_support::model_from_text(
    "set Name = spin\nset Materials = m\nset Bodies = b\n"
    "subsection Model\n set Thickness = 0.1\nend\n"
    "subsection Material m\n set Young's modulus = 30e9\n set Density = 2400\n"
    " set Viscous damping = 1e5\nend\n"
    "subsection Body b\n set Material = m\n set Lower left corner = -0.2, -0.1\n"
    " set Upper right corner = 0.2, 0.1\n set Element size = 0.05\n"
    " set Initial velocity = -20*y; 20*x\nend\n",
    "spin");
  const double   dt = 0.5 * m.critical.dt_critical;
  ExplicitSolver solver(test_support::solver_parts(m), dt, 2);
  const auto     start = solver.step_with_energy();
  while (solver.time() < M_PI / (2.0 * omega))
    solver.step();
  const auto end = solver.step_with_energy();

  std::vector<double> sxx, syy, sxy;
  bulk::cauchy_stress(m.triangles, m.state, sxx, syy, sxy);
  double largest = 0.0;
  for (unsigned int e = 0; e < m.mesh.n_triangles; ++e)
    largest = std::max({largest, std::abs(sxx[e]), std::abs(syy[e]), std::abs(sxy[e])});
  const double centrifugal = 2400.0 * omega * omega * 0.05; // rho omega^2 R^2, R^2 = 0.05 m^2
  std::printf("spin: largest stress %.4g Pa (centrifugal scale %.4g Pa), kinetic energy %.6f of start\n",
              largest, centrifugal, end.kinetic / start.kinetic);
  EXPECT_LT(largest, 10.0 * centrifugal);
  EXPECT_NEAR(end.kinetic / start.kinetic, 1.0, 1e-2);
  // The corner (0.2, 0.1) has turned by 90 degrees about the centre.
  unsigned int corner = 0;
  for (unsigned int i = 0; i < m.state.n_nodes(); ++i)
    if (std::abs(m.mesh.reference_x[i] - 0.2) < 1e-9 && std::abs(m.mesh.reference_y[i] - 0.1) < 1e-9)
      corner = i;
  const double angle = std::atan2(m.state.y[corner], m.state.x[corner]) - std::atan2(0.1, 0.2);
  EXPECT_NEAR(angle, omega * solver.time(), 0.01);
}

TEST(ElasticVerification, CriticalTimeStepIsSafeAndTight)
{
  auto m = test_support::model_from_text(beam_scene(0.05, 0.0, 0.0), "beam_dt");
  // Highest natural frequency by power iteration on M^-1 K, K applied by finite
  // differences of the force kernels (one step with a vanishing dt).
  auto &s = m.state;
  const unsigned int n = s.n_nodes();
  std::vector<double> vx(n), vy(n);
  for (unsigned int i = 0; i < n; ++i)
    vx[i] = std::sin(1.3 * i), vy[i] = std::cos(0.7 * i);
  const double eps = 1e-9;
  double       lambda = 0.0;
  for (int iteration = 0; iteration < 3000; ++iteration)
    {
      double norm = 0.0;
      for (unsigned int i = 0; i < n; ++i)
        norm += s.mass[i] * (vx[i] * vx[i] + vy[i] * vy[i]);
      norm = std::sqrt(norm);
      for (unsigned int i = 0; i < n; ++i)
        {
          vx[i] /= norm, vy[i] /= norm;
          s.x[i] = m.mesh.reference_x[i] + eps * vx[i];
          s.y[i] = m.mesh.reference_y[i] + eps * vy[i];
          s.vx[i] = s.vy[i] = 0.0;
        }
      ExplicitSolver probe(test_support::solver_parts(m), 1e-300, 1);
      probe.step();
      double rayleigh = 0.0;
      for (unsigned int i = 0; i < n; ++i)
        {
          // M^-1 K v, but only on free directions (constrained ones have 1/m = 0).
          const double kx = -s.fx[i] / eps * s.inverse_mass_x[i];
          const double ky = -s.fy[i] / eps * s.inverse_mass_y[i];
          rayleigh += s.mass[i] * (vx[i] * kx + vy[i] * ky);
          vx[i] = kx, vy[i] = ky;
        }
      lambda = rayleigh;
    }
  const double dt_true = 2.0 / std::sqrt(lambda);
  std::printf("dt_critical (bound) %.4g s, from the highest eigenvalue %.4g s, ratio %.3f\n",
              m.critical.dt_critical, dt_true, m.critical.dt_critical / dt_true);
  EXPECT_LE(m.critical.dt_critical, dt_true * 1.0001);
  EXPECT_GE(m.critical.dt_critical, 0.5 * dt_true);
}

TEST(ElasticVerification, RunAtTheCriticalStepIsStableAndBeyondItIsNot)
{
  for (const double ratio : {1.0, 1.6})
    {
      auto m = test_support::model_from_text(beam_scene(0.05), "beam_stability");
      ExplicitSolver solver(test_support::solver_parts(m), ratio * m.critical.dt_critical, 1);
      double residual = 0.0;
      for (int block = 0; block < 100 && std::isfinite(residual) && residual < 1.0; ++block)
        {
          const auto ledger = solver.step_with_energy();
          residual          = std::abs(ledger.residual()) / ledger.initial;
          for (int k = 0; k < 50; ++k)
            solver.step();
        }
      std::printf("dt / dt_critical = %.2f: relative energy residual %.3e\n", ratio, residual);
      if (ratio <= 1.0)
        EXPECT_LT(residual, 1e-3);
      else
        EXPECT_FALSE(residual < 1.0);
    }
}

// The ledger's kinetic energy is at v(n), half a kick past v(n - 1/2): half the viscous work of
// step n belongs to it. Counting only the steps before n leaves a residual of dt P_visc / 2, first
// order in dt and as large as the viscous power (the settling pile's impact, 3.5e-3 of its energy:
// doc/verification_stability.md 4). A few strongly damped triangles, stretched from the start:
// halving dt must divide the largest residual by about 4.
TEST(ElasticVerification, ViscousWorkIsCountedToSecondOrderInTheTimeStep)
{
  auto worst_residual = [](const double safety) {
    auto m = test_support::model_from_text(
      "set Name = damped_block\nset Materials = concrete\nset Bodies = block\n"
      "subsection Model\n set Thickness = 0.05\nend\n"
      "subsection Material concrete\n set Young's modulus = 30e9\n set Viscous damping = 2e5\nend\n"
      "subsection Body block\n set Material = concrete\n set Upper right corner = 0.04, 0.02\n"
      " set Element size = 0.01\n set Initial velocity = 2*(2*x/0.04 - 1); 0\nend\n",
      "damped_block");
    ExplicitSolver solver(test_support::solver_parts(m), safety * m.critical.dt_critical, 1);
    double         worst = 0.0;
    while (solver.time() < 2e-5)
      worst = std::max(worst, std::abs(solver.step_with_energy().residual()));
    return worst / (0.5 * 2400 * 0.04 * 0.02 * 0.05 * 4.0 / 3.0); // of the initial kinetic energy
  };
  const double coarse = worst_residual(0.3), fine = worst_residual(0.15);
  std::printf("damped block: largest residual %.3e at 0.3 dt_critical, %.3e at 0.15 (ratio %.2f)\n", coarse,
              fine, coarse / fine);
  // measured 3.25 and 2.2e-3 at 0.3 / 0.15 of the element-by-element bound (at 0.4 / 0.2 of the
  // row-sum bound, 3.19 and 2.5e-3; before the viscous half kick, 1.91 and 4.0e-2)
  EXPECT_GT(coarse / fine, 3.0);
  EXPECT_LT(coarse, 5e-3);
}
