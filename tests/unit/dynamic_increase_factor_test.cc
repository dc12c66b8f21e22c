// ctest-labels: fracture unit
// Unit tests of the tensile dynamic increase factor (Malvar & Ross 1998 form of
// CEB-FIP 1990, paper eqs. 6-7) and of the per-step rate limiter. Reference values
// computed by hand with 30-digit arithmetic (mpmath). SI units: strain rate 1/s, Pa.

#include <rc_fdem/joints/dynamic_increase_factor.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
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

  // The kernel's DIF is tabulated (256 nodes per octave, linear between them, the larger
  // branch): within its stated 5e-7 of the exact DIF at every rate, for strengths that
  // give delta from 0.015 to 0.06 and for three caps. An interval index off by one, or
  // the fraction read from the wrong mantissa bits, misses by 1e-4 or more.
  TEST(TensileDif, TabulatedDifIsWithinItsStatedErrorOfTheExact)
  {
    for (const double strength : {20.0e6, 47.0e6, 80.0e6})
      for (const double cap : {10.0, 160.0, 1.0e4})
        {
          const auto p       = make_tensile_dif_parameters(strength, cap);
          double     largest = 0.0;
          for (double log_rate = -6.0; log_rate < 4.3; log_rate += 0.000173)
            {
              const double rate  = std::pow(10.0, log_rate);
              const double exact = tensile_dynamic_increase_factor(p, rate);
              const double error = relative_error(tabulated_dynamic_increase_factor(p, rate), exact);
              ASSERT_LT(error, 5e-7) << "f'c " << strength << ", cap " << cap << ", rate " << rate;
              largest = std::max(largest, error);
            }
          // the bound is the interpolation's, not slack: the cube root's error nears it
          EXPECT_GT(largest, 1e-7) << "f'c " << strength << ", cap " << cap;
          // at and below rate_s, for a closing point and for NaN: exactly 1
          for (const double rate : {1e-6, 1e-9, 0.0, -3.0, std::numeric_limits<double>::quiet_NaN()})
            EXPECT_EQ(tabulated_dynamic_increase_factor(p, rate), 1.0) << rate;
          // past the cap: the cap's value
          EXPECT_EQ(tabulated_dynamic_increase_factor(p, 10.0 * cap), tabulated_dynamic_increase_factor(p, cap));
          EXPECT_LT(relative_error(tabulated_dynamic_increase_factor(p, cap),
                                   tensile_dynamic_increase_factor(p, cap)), 5e-7);
        }
    // at the nodes, the exact value of the larger branch (the branch point among them)
    const auto p = make_tensile_dif_parameters(47.0e6);
    for (std::int64_t b = 0; b <= p.last_interval; ++b)
      {
        const double ratio = std::ldexp(1.0 + double(b % dif_nodes_per_octave) / dif_nodes_per_octave,
                                        int(b / dif_nodes_per_octave));
        const double rate  = dif_static_strain_rate * ratio;
        if (rate > p.max_strain_rate)
          break; // capped: the cap's value (above)
        ASSERT_LT(relative_error(tabulated_dynamic_increase_factor(p, rate),
                                 tensile_dynamic_increase_factor(p, rate)), 1e-14) << "node " << b;
      }
  }

  // The factor a point carries: the limiter applied to the tabulated DIF.
  TEST(FactorRateLimiter, FollowsTheTabulatedDifWithinItsStep)
  {
    const auto p = make_tensile_dif_parameters(47.0e6);
    for (double log_rate = -9.0; log_rate < 3.0; log_rate += 0.0137)
      for (double previous = 1.0; previous < 2.5; previous += 0.00731)
        for (const double change : {0.0, 1e-4, 1e-3, 0.05})
          {
            const double rate = std::pow(10.0, log_rate);
            ASSERT_EQ(rate_limited_dynamic_factor(p, rate, previous, change),
                      limit_factor_change(previous, tabulated_dynamic_increase_factor(p, rate), change));
          }
    EXPECT_DOUBLE_EQ(rate_limited_dynamic_factor(p, 1e-9, 1.5, 0.1), 1.4); // closing: towards 1
  }
} // namespace
