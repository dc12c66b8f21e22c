// The settling's kinetic damping on two oscillators integrated by the leapfrog here: a
// slow one (the beam's first mode) and a fast pair that swing against each other with no
// net momentum (loose pieces ringing). The resets must come at the slow mode's kinetic
// peaks, not at the pair's, and a settling that waits for the rebound must start at the
// top of the slow mode's upward swing.
// ctest-labels: unit sequence
#include <rc_fdem/loading/settling_damping.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace rc_fdem;

namespace
{
  constexpr double slow_mass = 100.0, slow_stiffness = 1e4;  // omega 10 rad/s
  constexpr double pair_mass = 0.5, pair_stiffness = 2e5;     // omega of the pair 894 rad/s
  constexpr double dt        = 2e-5;

  // node 0: the slow oscillator (y, spring to its rest position 0); nodes 1 and 2: the
  // pair (y, a spring between them); x held (inverse mass 0): only y moves
  NodalState
  two_oscillators(const double slow_y, const double slow_vy)
  {
    NodalState s;
    s.resize(3);
    s.mass = {slow_mass, pair_mass, pair_mass};
    for (unsigned int i = 0; i < 3; ++i)
      s.inverse_mass_y[i] = 1.0 / s.mass[i];
    s.y  = {slow_y, 0.0, 0.0};
    s.vy = {slow_vy, 0.3, -0.3};
    return s;
  }

  void
  leapfrog_step(NodalState &s)
  {
    const double stretch = s.y[1] - s.y[2];
    s.fy                 = {-slow_stiffness * s.y[0], -pair_stiffness * stretch, pair_stiffness * stretch};
    for (unsigned int i = 0; i < 3; ++i)
      s.vy[i] += dt * s.fy[i] * s.inverse_mass_y[i], s.y[i] += dt * s.vy[i];
  }

  double
  pair_energy(const NodalState &s)
  {
    const double stretch = s.y[1] - s.y[2];
    return 0.5 * pair_mass * (s.vy[1] * s.vy[1] + s.vy[2] * s.vy[2]) + 0.5 * pair_stiffness * stretch * stretch;
  }

  const double slow_period = 2.0 * M_PI * std::sqrt(slow_mass / slow_stiffness);
} // namespace

TEST(SettlingDamping, TheCentreOfMassEnergyIgnoresMotionWithoutMomentum)
{
  const NodalState s = two_oscillators(0.0, 0.02);
  const auto       p = loading::free_momentum(s);
  EXPECT_DOUBLE_EQ(p.py, slow_mass * 0.02); // the pair's momenta cancel
  EXPECT_DOUBLE_EQ(p.my, slow_mass + 2.0 * pair_mass);
  EXPECT_EQ(p.mx, 0.0); // no free x direction
  EXPECT_NEAR(p.centre_of_mass_energy(), 0.5 * std::pow(slow_mass * 0.02, 2) / (slow_mass + 1.0), 1e-15);
  EXPECT_GT(loading::kinetic_energy(s, true), 2.0 * p.centre_of_mass_energy()); // the pair's share
}

// Released from a stretch, the slow mode's kinetic energy peaks a quarter period later, at
// its rest position; the pair's total kinetic energy peaks every 3.5 ms before that.
TEST(SettlingDamping, KineticResetsComeAtTheSlowModesPeak)
{
  NodalState               s = two_oscillators(0.01, 0.0);
  loading::SettlingDamping settling;
  settling.switch_on_kinetic(false);
  const double energy_before = 0.5 * slow_stiffness * 0.01 * 0.01 + pair_energy(s);
  double       first_reset   = -1.0;
  for (unsigned int n = 1; n * dt < 0.6 * slow_period && first_reset < 0.0; ++n)
    {
      leapfrog_step(s);
      if (settling.after_step(s, dt))
        first_reset = n * dt;
    }
  ASSERT_GT(first_reset, 0.0);
  EXPECT_NEAR(first_reset, 0.25 * slow_period, 2.0 * dt);
  // at rest near its rest position: one reset took the slow mode's energy
  EXPECT_EQ(s.vy[0], 0.0);
  EXPECT_LT(std::abs(s.y[0]), 2e-5);
  EXPECT_LT(0.5 * slow_stiffness * s.y[0] * s.y[0], 1e-5 * energy_before);
  // what it took is booked: the slow mode's energy and the pair's kinetic energy then
  EXPECT_GT(settling.removed_energy(), 0.5 * slow_stiffness * 0.01 * 0.01 * (1.0 - 1e-3));
  EXPECT_LT(settling.removed_energy(), energy_before);
}

// Rising through its rest position at the lift: the settling that waits for the rebound
// starts at the top of the swing (a quarter period), and its first reset comes at the
// next kinetic peak, on the way back down (half a period); the one from the lift resets
// at once.
TEST(SettlingDamping, AfterTheReboundTheSettlingStartsAtTheTopOfTheSwing)
{
  for (const bool after_rebound : {false, true})
    {
      NodalState               s = two_oscillators(0.0, 0.02);
      loading::SettlingDamping settling;
      settling.switch_on_kinetic(after_rebound);
      EXPECT_EQ(settling.waiting_for_rebound(), after_rebound);
      double started = after_rebound ? -1.0 : 0.0, first_reset = -1.0, highest = 0.0;
      for (unsigned int n = 1; n * dt < slow_period && first_reset < 0.0; ++n)
        {
          leapfrog_step(s);
          highest = std::max(highest, s.y[0]);
          if (settling.after_step(s, dt))
            first_reset = n * dt;
          if (started < 0.0 && !settling.waiting_for_rebound())
            started = n * dt;
        }
      ASSERT_GT(first_reset, 0.0);
      if (after_rebound)
        {
          EXPECT_NEAR(started, 0.25 * slow_period, 2.0 * dt);
          EXPECT_NEAR(first_reset, 0.5 * slow_period, 2.0 * dt);
          EXPECT_NEAR(highest, 0.02 * slow_period / (2.0 * M_PI), 1e-5); // the free swing's amplitude
        }
      else
        EXPECT_LT(first_reset, 3.0 * dt);
      EXPECT_LT(std::abs(s.y[0]), 2e-5);
      EXPECT_EQ(s.vy[0], 0.0);
    }
}

// The viscous form waits the same way: its rate is 0 until the top of the swing.
TEST(SettlingDamping, TheViscousFormWaitsForTheReboundToo)
{
  NodalState               s = two_oscillators(0.0, 0.02);
  loading::SettlingDamping settling;
  settling.switch_on_viscous(50.0, true);
  EXPECT_EQ(*settling.rate(), 0.0);
  unsigned int n = 0;
  while (settling.waiting_for_rebound() && ++n * dt < slow_period)
    {
      leapfrog_step(s);
      settling.after_step(s, dt);
    }
  EXPECT_NEAR(n * dt, 0.25 * slow_period, 2.0 * dt);
  EXPECT_EQ(*settling.rate(), 50.0);
  settling.switch_off();
  EXPECT_EQ(*settling.rate(), 0.0);
  EXPECT_FALSE(settling.waiting_for_rebound());
}
