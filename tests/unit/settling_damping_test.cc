// The settling's kinetic damping on two oscillators integrated by the leapfrog here: a
// slow one (the beam's first mode) and a fast pair that swing against each other with no
// net momentum (a loose piece ringing, where the probe sits). The resets must come at the
// slow mode's kinetic peaks, not at the pair's; a settling that waits for the rebound must
// start at the top of the slow swing, which the probe (the slow one's displacement plus
// one of the pair's) shows through the sequence's window of a millisecond.
// ctest-labels: unit sequence
#include <rc_fdem/loading/settling_damping.h>
#include <rc_fdem/loading/windowed_velocity.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace rc_fdem;

namespace
{
  constexpr double slow_mass = 100.0, slow_stiffness = 1e6; // omega 100 rad/s (16 Hz, a damaged beam's)
  constexpr double pair_mass = 0.5, pair_stiffness = 2e7;   // omega of the pair 8 944 rad/s (0.7 ms)
  constexpr double dt        = 2e-5;
  constexpr double window    = 1e-3; // s, as ImpactSequence::slow_motion_window
  const double     slow_period = 2.0 * M_PI * std::sqrt(slow_mass / slow_stiffness);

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
    s.vy = {slow_vy, 0.3, -0.3}; // the pair's ringing: 3.4e-5 m, 67 mm/s in the probe's window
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
  probe(const NodalState &s)
  {
    return s.y[0] + s.y[1];
  }

  // Steps the oscillators with the settling as the sequence runs it, its window full of the
  // motion before (the oscillators stepped back by one window first); the times (from 0)
  // of the settling's start and of its first reset (< 0: none within `duration`).
  struct SettlingRun
  {
    double started = -1.0, first_reset = -1.0, highest = -1.0;
  };
  SettlingRun
  run(NodalState &s, loading::SettlingDamping &settling, const double duration)
  {
    const unsigned int        window_steps = std::lround(window / dt);
    loading::WindowedVelocity motion(window_steps, dt);
    // the window's motion: the slow oscillator exactly one window before, the pair as it is
    const double omega = std::sqrt(slow_stiffness / slow_mass), y0 = s.y[0], v0 = s.vy[0];
    NodalState   before = s;
    before.y[0]  = y0 * std::cos(omega * window) - v0 / omega * std::sin(omega * window);
    before.vy[0] = y0 * omega * std::sin(omega * window) + v0 * std::cos(omega * window);
    motion.restart(probe(before));
    for (unsigned int n = 0; n < window_steps; ++n)
      {
        leapfrog_step(before);
        motion.push(probe(before));
      }
    s = before;
    SettlingRun r;
    if (!settling.waiting_for_rebound())
      r.started = 0.0;
    for (unsigned int n = 1; n * dt < duration && r.first_reset < 0.0; ++n)
      {
        leapfrog_step(s);
        motion.push(probe(s));
        r.highest = std::max(r.highest, s.y[0]);
        if (settling.after_step(s, dt, motion.velocity()))
          r.first_reset = n * dt;
        if (r.started < 0.0 && !settling.waiting_for_rebound())
          r.started = n * dt;
      }
    return r;
  }
} // namespace

TEST(WindowedVelocity, IsTheMeanVelocityOverItsWindow)
{
  loading::WindowedVelocity v(4, 0.5);
  v.restart(1.0);
  EXPECT_EQ(v.velocity(), 0.0);
  for (const double u : {2.0, 3.0, 4.0})
    v.push(u);
  EXPECT_DOUBLE_EQ(v.velocity(), (4.0 - 1.0) / 2.0); // the window still holds the start
  v.push(5.0);
  EXPECT_DOUBLE_EQ(v.velocity(), (5.0 - 1.0) / 2.0);
  v.push(7.0);
  EXPECT_DOUBLE_EQ(v.velocity(), (7.0 - 2.0) / 2.0); // the oldest value left
}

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
// its rest position; the pair's, and so the total kinetic energy, peaks every 0.35 ms
// before that.
TEST(SettlingDamping, KineticResetsComeAtTheSlowModesPeak)
{
  NodalState               s = two_oscillators(0.01, 0.0);
  loading::SettlingDamping settling;
  settling.switch_on_kinetic(0);
  const double slow_energy = 0.5 * slow_stiffness * 0.01 * 0.01;
  const double pair_energy = 0.5 * pair_mass * 2.0 * 0.3 * 0.3;
  const auto   r           = run(s, settling, 0.6 * slow_period);
  ASSERT_GT(r.first_reset, 0.0);
  EXPECT_NEAR(r.first_reset, 0.25 * slow_period, 2.0 * dt);
  // at rest near its rest position: one reset took the slow mode's energy
  EXPECT_EQ(s.vy[0], 0.0);
  EXPECT_LT(0.5 * slow_stiffness * s.y[0] * s.y[0], 1e-5 * slow_energy);
  // what it took is booked: the slow mode's energy and the pair's kinetic energy then
  EXPECT_GT(settling.removed_energy(), (1.0 - 1e-3) * slow_energy);
  EXPECT_LT(settling.removed_energy(), slow_energy + pair_energy);
}

// Rising through its rest position at the lift: the settling that waits for the rebound
// starts at the top of the swing (a quarter period, and half a window for the window's
// lag), and its first reset comes at the next kinetic peak, on the way back down (half a
// period); the one from the lift resets at once.
TEST(SettlingDamping, AfterTheReboundTheSettlingStartsAtTheTopOfTheSwing)
{
  for (const bool after_rebound : {false, true})
    {
      NodalState               s = two_oscillators(0.0, 1.0);
      loading::SettlingDamping settling;
      settling.switch_on_kinetic(after_rebound ? 1 : 0);
      EXPECT_EQ(settling.waiting_for_rebound(), after_rebound);
      const SettlingRun r = run(s, settling, slow_period);
      ASSERT_GT(r.first_reset, 0.0);
      if (after_rebound)
        {
          // the ringing moves the top by up to its share of the windowed speed over the
          // slow acceleration: 67e-3 / 100 s
          EXPECT_NEAR(r.started, 0.25 * slow_period + 0.5 * window, window);
          EXPECT_NEAR(r.first_reset, 0.5 * slow_period, 2.0 * dt);
          EXPECT_NEAR(r.highest, 1.0 * slow_period / (2.0 * M_PI), 1e-5); // the free swing's amplitude
        }
      else
        EXPECT_LT(r.first_reset, 3.0 * dt);
      EXPECT_LT(std::abs(s.y[0]), 1.0 * 2.0 * dt); // stopped at its rest position
      EXPECT_EQ(s.vy[0], 0.0);
    }
}

// Waiting for two rebounds: the first top (a quarter period) passes, the settling starts at
// the second (five quarters) and resets at the kinetic peak after it (one and a half
// periods). The pair's ringing (67 mm/s in the window) flips the window's velocity about 0
// at the top and at the trough: without the descent speed (0.1 m/s) between them, the
// jitter counts as tops and the settling starts at the first.
TEST(SettlingDamping, ItCanWaitForASecondRebound)
{
  NodalState               s = two_oscillators(0.0, 1.0);
  loading::SettlingDamping settling;
  settling.switch_on_kinetic(2, 0.1);
  const SettlingRun r = run(s, settling, 2.0 * slow_period);
  ASSERT_GT(r.first_reset, 0.0);
  EXPECT_NEAR(r.started, 1.25 * slow_period + 0.5 * window, window);
  EXPECT_NEAR(r.first_reset, 1.5 * slow_period, 2.0 * dt);
  EXPECT_LT(std::abs(s.y[0]), 1.0 * 2.0 * dt);
  EXPECT_EQ(s.vy[0], 0.0);
}

// The viscous form waits the same way: its rate is 0 until the top of the swing.
TEST(SettlingDamping, TheViscousFormWaitsForTheReboundToo)
{
  NodalState               s = two_oscillators(0.0, 1.0);
  loading::SettlingDamping settling;
  settling.switch_on_viscous(50.0, 1);
  EXPECT_EQ(*settling.rate(), 0.0);
  const SettlingRun r = run(s, settling, 0.3 * slow_period);
  EXPECT_NEAR(r.started, 0.25 * slow_period + 0.5 * window, window);
  EXPECT_LT(r.first_reset, 0.0); // the viscous form takes no velocity away at once
  EXPECT_EQ(*settling.rate(), 50.0);
  settling.switch_off();
  EXPECT_EQ(*settling.rate(), 0.0);
  EXPECT_FALSE(settling.waiting_for_rebound());
}
