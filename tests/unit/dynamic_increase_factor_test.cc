// ctest-labels: fracture unit
// Unit tests of the tensile dynamic increase factor (Malvar & Ross 1998 form of
// CEB-FIP 1990, paper eqs. 6-7) and of the per-step rate limiter. Reference values
// computed by hand with 30-digit arithmetic (mpmath). SI units: strain rate 1/s, Pa.

#include <rc_fdem/joints/dynamic_increase_factor.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace
{
  using namespace rc_fdem::joints;

  double
  relative_error(const double value, const double reference)
  {
    return std::abs(value - reference) / std::abs(reference);
  }

  TEST(TensileDif, ConstantsFollowMalvarRoss)
  {
    // f'c = 30 MPa: delta = 1 / (1 + 8 * 3) = 0.04, beta = 10^(6 * 0.04 - 2) = 10^-1.76
    const TensileDifParameters p = make_tensile_dif_parameters(30.0e6);
    EXPECT_LT(relative_error(p.exponent, 0.04), 1e-15);
    EXPECT_LT(relative_error(p.beta, 0.0173780082874937546699959956172), 1e-14);
    EXPECT_EQ(p.max_strain_rate, 160.0);
  }

  TEST(TensileDif, BothBranchesAgainstHandValues)
  {
    const TensileDifParameters p = make_tensile_dif_parameters(30.0e6);
    struct Point
    {
      double rate, dif;
    };
    // rate <= 1/s: (rate / 1e-6)^0.04; rate > 1/s: beta (rate / 1e-6)^(1/3)
    for (const Point point :
         {Point{1e-4, 1.20226443461741290583261271519},
          Point{1e-2, 1.44543977074592751193148154584}, Point{0.5, 1.69028057370024998690771345072},
          Point{1.0, 1.73780082874937546699959956172}, Point{10.0, 3.74397838982381138003580236734},
          Point{100.0, 8.06615692176613419041985640797},
          Point{160.0, 9.43423436738106629926905040501}})
      EXPECT_LT(relative_error(tensile_dynamic_increase_factor(p, point.rate), point.dif), 1e-13)
          << "rate " << point.rate;

    // the Saatci beams' concrete, f'c = 44.7 MPa
    const TensileDifParameters saatci = make_tensile_dif_parameters(44.7e6);
    EXPECT_LT(relative_error(saatci.exponent, 0.0272034820457018498367791077258), 1e-14);
    EXPECT_LT(relative_error(tensile_dynamic_increase_factor(saatci, 1e-4),
                             1.13346199835663167206303592505),
              1e-13);
    EXPECT_LT(relative_error(tensile_dynamic_increase_factor(saatci, 10.0),
                             3.13728682443733582273309610475),
              1e-13);
  }

  TEST(TensileDif, BranchesMeetAtOnePerSecond)
  {
    for (const double strength : {20.0e6, 30.0e6, 44.7e6, 80.0e6})
      {
        const TensileDifParameters p = make_tensile_dif_parameters(strength);
        // the two expressions of eq. (6), both evaluated at 1/s
        const double low  = std::pow(1e6, p.exponent);
        const double high = p.beta * std::cbrt(1e6);
        EXPECT_LT(relative_error(high, low), 1e-14) << "f'c = " << strength;
        // and the function is continuous across 1/s
        const double below = tensile_dynamic_increase_factor(p, 1.0 - 1e-12);
        const double above = tensile_dynamic_increase_factor(p, 1.0 + 1e-12);
        EXPECT_LT(relative_error(above, below), 1e-11);
        // the kink: log-log slope delta below, 1/3 above
        const double eps         = 1e-4;
        const double slope_below = std::log(tensile_dynamic_increase_factor(p, 1.0) /
                                            tensile_dynamic_increase_factor(p, 1.0 - eps)) /
                                   -std::log(1.0 - eps);
        const double slope_above = std::log(tensile_dynamic_increase_factor(p, 1.0 + eps) /
                                            tensile_dynamic_increase_factor(p, 1.0)) /
                                   std::log(1.0 + eps);
        EXPECT_NEAR(slope_below, p.exponent, 1e-8);
        EXPECT_NEAR(slope_above, 1.0 / 3.0, 1e-8);
      }
  }

  TEST(TensileDif, StaticRatesGiveOneAndFastRatesAreCapped)
  {
    const TensileDifParameters p = make_tensile_dif_parameters(30.0e6);
    for (const double rate : {1e-6, 1e-7, 0.0, -5.0, std::numeric_limits<double>::quiet_NaN()})
      EXPECT_EQ(tensile_dynamic_increase_factor(p, rate), 1.0) << "rate " << rate;
    EXPECT_EQ(tensile_dynamic_increase_factor(p, 1000.0),
              tensile_dynamic_increase_factor(p, 160.0));
    const TensileDifParameters uncapped = make_tensile_dif_parameters(30.0e6, 1.0e4);
    EXPECT_LT(relative_error(tensile_dynamic_increase_factor(uncapped, 1000.0),
                             17.3780082874937546699959956172),
              1e-13);
    // increasing in the rate
    double previous = 1.0;
    for (double rate = 2e-6; rate < 200.0; rate *= 1.5)
      {
        const double dif = tensile_dynamic_increase_factor(p, rate);
        EXPECT_GT(dif, previous);
        previous = dif;
      }
  }

  TEST(TensileDif, RejectsBadInput)
  {
    for (const double bad : {0.0, -30.0e6, std::numeric_limits<double>::quiet_NaN()})
      {
        try
          {
            make_tensile_dif_parameters(bad);
            ADD_FAILURE() << "accepted f'c = " << bad;
          }
        catch (const std::invalid_argument &error)
          {
            EXPECT_NE(std::string(error.what()).find("compressive strength"), std::string::npos);
          }
      }
    EXPECT_THROW(make_tensile_dif_parameters(30.0e6, 1e-6), std::invalid_argument);
  }

  TEST(FactorRateLimiter, MovesAtMostMaxChangePerCall)
  {
    EXPECT_DOUBLE_EQ(limit_factor_change(1.2, 2.0, 0.1), 1.3); // capped rise
    EXPECT_DOUBLE_EQ(limit_factor_change(1.2, 1.0, 0.1), 1.1); // capped fall
    EXPECT_EQ(limit_factor_change(1.2, 1.25, 0.1), 1.25);      // within the cap: the target
    EXPECT_EQ(limit_factor_change(1.2, 3.0, 0.0), 1.2);        // zero cap: frozen
    // a one-step spike in the target moves the factor by one cap only
    double factor = 1.0;
    for (const double target : {1.0, 1.0, 9.0, 1.0, 1.0})
      factor = limit_factor_change(factor, target, 0.05);
    EXPECT_DOUBLE_EQ(factor, 1.0);
    factor = 1.0;
    for (int step = 0; step < 10; ++step)
      factor = limit_factor_change(factor, 9.0, 0.05);
    EXPECT_NEAR(factor, 1.5, 1e-12);
  }

  // The pass's shortcut (no pow where the limiter clamps) must give the bits of the
  // limiter applied to the exact DIF, for every rate and every factor a point can
  // carry (a bracket too narrow by one octave fails here).
  TEST(FactorRateLimiter, ShortcutGivesTheBitsOfTheExactDif)
  {
    for (const double strength : {20.0e6, 47.0e6, 80.0e6})
      for (const double cap : {10.0, 160.0, 1.0e4})
        {
          const auto p = make_tensile_dif_parameters(strength, cap);
          for (double log_rate = -9.0; log_rate < 5.0; log_rate += 0.0137)
            for (double previous = 1.0; previous < 2.5; previous += 0.00731)
              for (const double change : {0.0, 1e-4, 1e-3, 0.05})
                {
                  const double rate  = std::pow(10.0, log_rate);
                  const double exact = limit_factor_change(
                    previous, tensile_dynamic_increase_factor(p, rate), change);
                  const double fast = rate_limited_dynamic_factor(p, rate, previous, change);
                  ASSERT_EQ(fast, exact) << "f'c " << strength << ", rate " << rate
                                         << ", factor " << previous << ", change " << change;
                }
        }
    // exactly at the octave boundaries and the branch point
    const auto p = make_tensile_dif_parameters(47.0e6);
    for (int e = 0; e < dif_octaves; ++e)
      for (const double scale : {1.0 - 1e-15, 1.0, 1.0 + 1e-15})
        for (const double previous : {1.0, p.octave_below[e], p.octave_above[e], 2.0})
          {
            const double rate = std::ldexp(dif_static_strain_rate, e) * scale;
            EXPECT_EQ(rate_limited_dynamic_factor(p, rate, previous, 1e-3),
                      limit_factor_change(previous, tensile_dynamic_increase_factor(p, rate), 1e-3))
              << "octave " << e << ", rate " << rate << ", factor " << previous;
          }
  }
} // namespace
