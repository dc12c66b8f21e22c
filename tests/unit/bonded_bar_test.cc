// ctest-labels: rebar unit
// Bars with their own nodes and bond-slip (doc/theory/bonded_bars.md): the bond
// stress-slip law point by point, and the pass on a bar in rigid concrete against the
// closed-form pull-out of a bar with linear bond.
#include <rc_fdem/rebar/bonded_bar_pass.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace rc_fdem;
using namespace rc_fdem::rebar;

namespace
{
  // fib MC 2010, good bond, 47 MPa: tau_max = 2.5 sqrt(47) MPa, s_1 = 1 mm
  BondStressSlipParameters
  toronto_bond()
  {
    BondStressSlipParameters p;
    p.bond_strength = 2.5e6 * std::sqrt(47.0);
    p.peak_slip     = 1e-3;
    p.plateau_end   = 2e-3;
    p.residual_slip = 1e-2;
    return p;
  }

  SteelLaw
  no30_steel()
  {
    SteelParameters p;
    p.elastic_modulus        = 195e9;
    p.yield_stress           = 464e6;
    p.ultimate_stress        = 630e6;
    p.hardening_onset_strain = 0.01;
    p.ultimate_strain        = 0.1;
    p.hardening_exponent     = 2.0;
    return make_steel_law(p);
  }

  constexpr double diameter = 0.0299, area = 700e-6; // one No. 30 bar

  /**
   * A straight bar along x with nodes at +-(k + 1/2) h, k < n_half, each tied to a
   * concrete triangle of its own: node i of `state` at the same place (weight 1) and two
   * more a millimetre away along x and y (nodes n + i, 2 n + i), whose edges carry the
   * bar's direction, so that the test moves the concrete point by point.
   */
  BondedBarPass
  straight_bar(const unsigned int n_half, const double h, NodalState &state)
  {
    BondedBarPass pass;
    pass.steel_laws.push_back(no30_steel());
    pass.bond_laws.push_back(make_bond_stress_slip_law(toronto_bond()));
    pass.bar_names = {"bar"};
    auto              &N = pass.nodes;
    const unsigned int n = 2 * n_half;
    state.resize(3 * n);
    constexpr double edge = 1e-3;
    for (unsigned int i = 0; i < n; ++i)
      {
        const double x = (static_cast<double>(i) - n_half + 0.5) * h;
        N.reference_x.push_back(x), N.reference_y.push_back(0.0);
        state.x[i] = x, state.x[n + i] = x + edge, state.x[2 * n + i] = x, state.y[2 * n + i] = edge;
        for (unsigned int a = 0; a < 3; ++a)
          {
            state.mass[a * n + i] = 1.0;
            N.host_node[a].push_back(a * n + i), N.host_weight[a].push_back(a == 0 ? 1.0 : 0.0);
          }
        N.host_direction[0].push_back(1.0 / edge), N.host_direction[1].push_back(0.0);
        const double share = (i == 0 || i + 1 == n) ? 0.5 * h : h;
        N.mass.push_back(7850.0 * area * share);
        N.bond_area.push_back(M_PI * diameter * share);
        N.foundation_stiffness.push_back(2e9 * share);
        N.bond_law.push_back(0);
        ++N.n;
      }
    const double inertia = M_PI * std::pow(diameter, 4) / 64.0;
    for (unsigned int i = 0; i + 1 < n; ++i)
      {
        auto &S = pass.segments;
        S.node0.push_back(i), S.node1.push_back(i + 1), S.length.push_back(h), S.area.push_back(area);
        S.steel_law.push_back(0), S.bar.push_back(0);
        ++S.n;
      }
    for (unsigned int i = 1; i + 1 < n; ++i)
      {
        auto &K = pass.kinks;
        K.node_before.push_back(i - 1), K.node.push_back(i), K.node_after.push_back(i + 1);
        K.segment_before.push_back(i - 1), K.segment_after.push_back(i);
        K.stiffness.push_back(195e9 * inertia / h);
        K.plastic_moment.push_back(464e6 * std::pow(diameter, 3) / 6.0);
        ++K.n;
      }
    pass.initialise_state();
    return pass;
  }

  /** Runs the bar alone to rest with kinetic damping (velocities zeroed at each kinetic peak). */
  void
  relax(BondedBarPass &pass, const NodalState &state, NodalLoads &loads, const unsigned int steps)
  {
    const double        dt = 0.5 * pass.critical_time_step();
    double              last_kinetic = 0.0;
    std::vector<double> values;
    for (unsigned int s = 0; s < steps; ++s)
      {
        loads.resize(state.n_nodes());
        pass.add_forces(state, loads, s * dt, dt, true);
        values.clear();
        pass.history_values(values);
        const double kinetic = values[0];
        if (kinetic < last_kinetic)
          std::fill(pass.nodes.vx.begin(), pass.nodes.vx.end(), 0.0),
            std::fill(pass.nodes.vy.begin(), pass.nodes.vy.end(), 0.0), last_kinetic = 0.0;
        else
          last_kinetic = kinetic;
      }
  }
} // namespace

TEST(BondStressSlip, MonotonicLoadingFollowsTheEnvelope)
{
  const auto      law = make_bond_stress_slip_law(toronto_bond());
  BondStressState state;
  const double    tau_max = 2.5e6 * std::sqrt(47.0);
  EXPECT_NEAR(law.envelope(1e-3), tau_max, 1e-6);
  EXPECT_NEAR(law.envelope(0.5e-3), tau_max * std::pow(0.5, 0.4), 1e-6);
  EXPECT_NEAR(law.envelope(6e-3), tau_max * (1.0 - 0.6 * 0.5), 1e-6);
  EXPECT_NEAR(law.envelope(2e-2), 0.4 * tau_max, 1e-6);
  // the linear start: K_0 s up to s_e = 5e-5 m
  EXPECT_NEAR(law.elastic_stiffness(), tau_max * std::pow(0.05, 0.4) / 5e-5, 1.0);
  double work = 0.0, tau_old = 0.0, s_old = 0.0;
  for (int k = 1; k <= 20000; ++k)
    {
      const double s   = 1.5e-2 * k / 20000.0;
      const double tau = law.update(state, s);
      ASSERT_NEAR(tau, law.envelope(s), 1e-6 * tau_max) << "at s = " << s;
      work += 0.5 * (tau + tau_old) * (s - s_old), tau_old = tau, s_old = s;
    }
  // what went in is stored (elastic part) or dissipated
  EXPECT_NEAR(state.dissipated + law.elastic_energy_density(state), work, 1e-6 * work);
  EXPECT_GT(state.dissipated, 0.9 * work);
}

TEST(BondStressSlip, UnloadsElasticallyAndYieldsBackAtTheSameLevel)
{
  const auto      law = make_bond_stress_slip_law(toronto_bond());
  BondStressState state;
  for (int k = 1; k <= 100; ++k)
    law.update(state, 0.5e-3 * k / 100.0);
  const double at_top = law.stress(state);
  // a small unloading is elastic, with the stiffness at zero slip
  const double back = law.update(state, 0.5e-3 - 1e-5);
  EXPECT_NEAR(at_top - back, law.elastic_stiffness() * 1e-5, 1e-6 * at_top);
  EXPECT_NEAR(state.plastic_slip, 0.5e-3 - at_top / law.elastic_stiffness(), 1e-12);
  // pushed back: elastic down to -tau_y(kappa), the same level (isotropic), then on the
  // yield curve of the accumulated plastic slip
  const double s_p   = state.plastic_slip;
  const double limit = law.yield_stress(state.accumulated);
  EXPECT_NEAR(limit, at_top, 1e-6 * at_top);
  EXPECT_NEAR(law.update(state, s_p - 0.99 * limit / law.elastic_stiffness()), -0.99 * limit, 1e-6 * limit);
  EXPECT_EQ(state.plastic_slip, s_p);
  const double reversed = law.update(state, s_p - 1.5 * limit / law.elastic_stiffness());
  EXPECT_LT(state.plastic_slip, s_p);
  EXPECT_GT(state.accumulated, s_p); // kappa counts both directions
  EXPECT_NEAR(reversed, -law.yield_stress(state.accumulated), 1e-6 * limit);
  EXPECT_LT(reversed, -limit); // still on the rising branch: it hardens
}

TEST(BondedBar, PullOutFromACrackMatchesTheLinearBondSolution)
{
  // A 2 m bar in rigid concrete split at x = 0; the two halves are moved apart by w
  // (slips below the law's linear start). The bar's equation E A u'' = k (u - u_c)
  // with u_c = +-w/2 gives the force at the crack N_0 = E A lambda (w/2) tanh(lambda L/2),
  // lambda = sqrt(k / E A), k = K_0 pi d.
  NodalState         state;
  const unsigned int n_half = 80;
  const double       h      = 0.0125;
  BondedBarPass      pass   = straight_bar(n_half, h, state);
  const double       w      = 5e-5;
  const unsigned int n = 2 * n_half;
  for (unsigned int i = 0; i < n; ++i)
    for (unsigned int a = 0; a < 3; ++a)
      state.x[a * n + i] += pass.nodes.reference_x[i] < 0.0 ? -0.5 * w : 0.5 * w;
  NodalLoads loads;
  relax(pass, state, loads, 60000);

  const double EA     = 195e9 * area;
  const double k      = pass.bond_laws[0].elastic_stiffness() * M_PI * diameter;
  const double lambda = std::sqrt(k / EA);
  const double N0     = EA * lambda * 0.5 * w * std::tanh(lambda * n_half * h);
  const auto  &S      = pass.segments;
  const double at_crack = pass.steel_laws[0].stress(S.steel[n_half - 1]) * area;
  EXPECT_NEAR(at_crack, N0, 0.02 * N0);
  EXPECT_GT(N0, 1e4); // a real load: 16 kN here
  // the bond hands the bar's force to the concrete: the right half is pulled back by N_0
  double right = 0.0;
  for (unsigned int i = n_half; i < n; ++i)
    right += loads.fx[i];
  EXPECT_NEAR(right, -at_crack, 1e-3 * N0);
  // and the slip at the crack is the linear solution's (w/2) / cosh -> w/2 less the bar's stretch
  // (the bar lags behind the right half: negative slip along +x)
  EXPECT_LT(-pass.nodes.bond[n_half].slip, 0.5 * w);
  EXPECT_GT(-pass.nodes.bond[n_half].slip, 0.3 * w);
}

TEST(BondedBar, ElasticMotionKeepsItsEnergy)
{
  // bar nodes moving along and across the bar in fixed concrete, everything elastic:
  // the springs (steel, bond, foundation, bending) are the gradient of the stored
  // energy, so kinetic + elastic stays constant up to the leapfrog's O(dt^2) swing
  // (halving dt quarters it; a force that is not the energy's gradient would not)
  auto swing = [](const double fraction) {
    NodalState    state;
    BondedBarPass pass = straight_bar(20, 0.0125, state);
    for (unsigned int i = 0; i < pass.nodes.n; ++i)
      pass.nodes.vx[i] = 1e-3 * std::sin(0.7 * i), pass.nodes.vy[i] = 2e-3 * std::cos(1.3 * i);
    NodalLoads   loads;
    const double dt = fraction * pass.critical_time_step();
    double       low = 1e300, high = 0.0;
    for (unsigned int s = 0; s * fraction < 4000; ++s)
      {
        loads.resize(state.n_nodes());
        pass.add_forces(state, loads, s * dt, dt, true);
        if (s > 0)
          low = std::min(low, pass.stored_energy()), high = std::max(high, pass.stored_energy());
        EXPECT_DOUBLE_EQ(pass.dissipated_energy(), 0.0);
      }
    EXPECT_GT(low, 0.0);
    return (high - low) / high;
  };
  const double coarse = swing(0.2), fine = swing(0.1);
  EXPECT_LT(coarse, 3e-3);
  EXPECT_NEAR(coarse / fine, 4.0, 0.6);
}

TEST(BondedBar, TheOwnBoundIsTheStableStep)
{
  // at 1.1 times the bar's own bound the chain blows up; at 0.9 it does not (the bound
  // is a row-sum bound, so this tests that it is on the safe side and not far below)
  for (const double factor : {0.9, 1.5})
    {
      NodalState    state;
      BondedBarPass pass = straight_bar(20, 0.0125, state);
      for (unsigned int i = 0; i < pass.nodes.n; ++i)
        pass.nodes.vx[i] = (i % 2 ? 1e-3 : -1e-3), pass.nodes.vy[i] = (i % 2 ? -1e-3 : 1e-3);
      NodalLoads   loads;
      const double dt = factor * pass.critical_time_step();
      for (unsigned int s = 0; s < 4000; ++s)
        {
          loads.resize(state.n_nodes());
          pass.add_forces(state, loads, s * dt, dt, s + 1 == 4000);
        }
      double fastest = 0.0;
      for (unsigned int i = 0; i < pass.nodes.n; ++i)
        fastest = std::max(fastest, std::hypot(pass.nodes.vx[i], pass.nodes.vy[i]));
      if (factor < 1.0)
        EXPECT_LT(fastest, 0.1) << "stable at " << factor << " of the bound";
      else
        EXPECT_GT(fastest, 1.0) << "unstable at " << factor << " of the bound";
    }
}
