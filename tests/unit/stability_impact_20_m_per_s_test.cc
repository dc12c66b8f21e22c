// ctest-labels: stability verification
//
// Hard case (doc/verification_stability.md 4): SS2a's 211 kg drop-weight at 20 m/s on the
// coarse beam (tests/scenes/hard_fast_ss2a_20ms).
#include "fast_impact_case.h"

using namespace rc_fdem;

TEST(Stability, Impact20MetresPerSecondFragmentsTheBeamUnderThePlate)
{
  const auto f = test_support::run_fast_impact(20);
  // measured (session 23, 1.72e5 Pa s): residual 1.73e-3, fastest node 35.9 m/s, 470 broken
  // joints, 110 pieces within 0.3 m of midspan, the weight at -0.47 m/s after 15 ms
  // (5e5 Pa s: 1.40e-3, 32.7 m/s, 422, 115, -1.43 m/s)
  // speed bound: 3 x the impact speed (a free face struck elastically moves at most 2 v)
  test_support::expect_sound(f.run, 2e-3, 3.0 * 20.0);
  EXPECT_GE(f.broken, 300u);
  EXPECT_GE(f.pieces_under_plate, 60u);
  // the beam stops the weight: it keeps less than 2 % of its energy ((3 / 20)^2)
  EXPECT_GT(f.weight_speed_end, -3.0);
}
