// The settling's mass-proportional damping f = -alpha m v, applied by the triangle pass
// (SolverParts::mass_damping_rate): the same bits as the force pass that applied it
// until session 17, its work and the kinetic energy that the pass sums, and nothing
// when the rate is 0.
// ctest-labels: unit sequence
#include <rc_fdem/loading/settling_damping.h>
#include <rc_fdem/time/explicit_solver.h>

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "scene_fixture.h"

using namespace rc_fdem;

namespace
{
  // A simply supported elastic beam, bonded joints, no viscosity, set swinging in its
  // first mode; the supports hold some directions (inverse mass 0), which the damping
  // must leave alone.
  std::string
  swinging_beam()
  {
    std::ostringstream s;
    s << "set Name = beam\nset Materials = concrete\nset Bodies = beam\n"
         "set Constraints = left, right\n"
         "subsection Model\n set Thickness = 0.25\nend\n"
         "subsection Material concrete\n set Young's modulus = 30e9\n set Poisson's ratio = 0.2\n"
         " set Density = 2400\n set Joint normal penalty = 3e12\nend\n"
         "subsection Body beam\n set Material = concrete\n set Upper right corner = 2.0, 0.2\n"
         " set Element size = 0.05\n set Initial velocity = 0.01*y; -0.05*sin(pi*x/2.0)\nend\n"
         "subsection Constraint left\n set Selector = nearest vertex\n set Point = 0, 0.1\nend\n"
         "subsection Constraint right\n set Selector = nearest vertex\n set Point = 2.0, 0.1\n"
         " set Directions = y\nend\n";
    return s.str();
  }

  // What the settling's force pass did: -alpha m v(n - 1/2) on the free directions,
  // added to the nodal loads after every other pass.
  class MassDampingPass final : public ForcePass
  {
  public:
    explicit MassDampingPass(const double alpha)
      : alpha(alpha)
    {}
    void
    add_forces(const NodalState &s, NodalLoads &loads, double, double, bool) override
    {
      for (unsigned int i = 0; i < s.n_nodes(); ++i)
        {
          const double fx = s.inverse_mass_x[i] > 0.0 ? -alpha * s.mass[i] * s.vx[i] : 0.0;
          const double fy = s.inverse_mass_y[i] > 0.0 ? -alpha * s.mass[i] * s.vy[i] : 0.0;
          loads.fx[i] += fx, loads.fy[i] += fy;
        }
    }
    double
    stored_energy() const override
    {
      return 0.0;
    }
    double
    dissipated_energy() const override
    {
      return 0.0;
    }
    std::string
    effect_name() const override
    {
      return "mass damping (as a pass)";
    }
    void
    history_names(std::vector<std::string> &) const override
    {}
    void
    history_values(std::vector<double> &) const override
    {}
    void
    save(checkpoint::CheckpointWriter &, const std::string &) const override
    {}
    void
    load(const checkpoint::CheckpointReader &, const std::string &) override
    {}

  private:
    double alpha;
  };

  constexpr double alpha = 400.0; // 1/s: the first mode (about 80 Hz) at a damping ratio near 0.4
} // namespace

TEST(MassDamping, TheTrianglePassGivesTheBitsOfTheForcePass)
{
  auto as_pass = test_support::model_from_text(swinging_beam(), "mass_damping_pass");
  auto in_kernel = test_support::model_from_text(swinging_beam(), "mass_damping_kernel");
  const double dt = 0.5 * as_pass.critical.dt_critical;

  MassDampingPass          pass(alpha);
  std::vector<ForcePass *> passes{&pass};
  as_pass.loads.resize(as_pass.state.n_nodes());
  SolverParts with_pass = test_support::solver_parts(as_pass);
  with_pass.force_passes = passes, with_pass.loads = &as_pass.loads;
  ExplicitSolver by_pass(with_pass, dt, 2);

  loading::SettlingDamping settling;
  settling.switch_on_viscous(alpha, 0);
  SolverParts with_rate       = test_support::solver_parts(in_kernel);
  with_rate.mass_damping_rate = settling.rate();
  ExplicitSolver by_kernel(with_rate, dt, 2);

  for (int k = 0; k < 400; ++k)
    by_pass.step(), by_kernel.step();
  ASSERT_EQ(as_pass.state.x.size(), in_kernel.state.x.size());
  for (unsigned int i = 0; i < as_pass.state.n_nodes(); ++i)
    {
      ASSERT_EQ(as_pass.state.x[i], in_kernel.state.x[i]) << i;
      ASSERT_EQ(as_pass.state.y[i], in_kernel.state.y[i]) << i;
      ASSERT_EQ(as_pass.state.vx[i], in_kernel.state.vx[i]) << i;
      ASSERT_EQ(as_pass.state.vy[i], in_kernel.state.vy[i]) << i;
    }
}

TEST(MassDamping, ItsWorkClosesTheBalanceAndItsKineticEnergyIsTheState)
{
  auto         m  = test_support::model_from_text(swinging_beam(), "mass_damping_work");
  const double dt = 0.5 * m.critical.dt_critical;
  loading::SettlingDamping settling;
  SolverParts parts       = test_support::solver_parts(m);
  parts.mass_damping_rate = settling.rate();
  ExplicitSolver solver(parts, dt, 2);

  const energy::EnergyLedger start = solver.step_with_energy();
  EXPECT_FALSE(solver.kinetic_energy_after_damped_step()) << "off: no sum";
  EXPECT_EQ(solver.mass_damping_work(), 0.0);
  settling.switch_on_viscous(alpha, 0);
  double worst_kinetic_error = 0.0;
  while (solver.time() < 5e-3) // alpha t = 2
    {
      solver.step();
      settling.book_viscous_work(solver.mass_damping_work());
      ASSERT_TRUE(solver.kinetic_energy_after_damped_step());
      const double direct = loading::kinetic_energy(m.state, false);
      worst_kinetic_error =
        std::max(worst_kinetic_error, std::abs(*solver.kinetic_energy_after_damped_step() - direct) / direct);
    }
  // the ledger of a history step is at x(n), before that step's damping was booked
  const energy::EnergyLedger ledger  = solver.step_with_energy();
  const double               removed = settling.removed_energy();
  settling.book_viscous_work(solver.mass_damping_work());
  const double balance = ledger.kinetic + ledger.strain + ledger.bond + removed - start.initial;
  std::printf("mass damping: removed %.4g of %.4g J, balance %.3e J, kinetic energy to %.1e\n", removed,
              start.initial, balance, worst_kinetic_error);
  EXPECT_GT(removed, 0.5 * start.initial); // about exp(-alpha t) of it is left
  EXPECT_LT(std::abs(balance), 2e-4 * start.initial); // measured 8e-5
  EXPECT_LT(worst_kinetic_error, 1e-12);

  settling.switch_off();
  solver.step();
  EXPECT_EQ(solver.mass_damping_work(), 0.0);
  EXPECT_FALSE(solver.kinetic_energy_after_damped_step());
}
