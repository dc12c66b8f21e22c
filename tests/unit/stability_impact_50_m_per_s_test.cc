// ctest-labels: stability verification
//
// Hard case (doc/verification_stability.md 4): SS2a's 211 kg drop-weight at 50 m/s on the
// coarse beam (tests/scenes/hard_fast_ss2a_50ms).
#include "fast_impact_case.h"

using namespace rc_fdem;

TEST(Stability, Impact50MetresPerSecondFragmentsTheBeamUnderThePlate)
{
  const auto f = test_support::run_fast_impact(50);
  // measured (session 23, 1.72e5 Pa s): residual 1.40e-3, fastest node 90.9 m/s, 625 broken
  // joints, 198 pieces within 0.3 m of midspan; after 10 ms the weight still at -23 m/s, its
  // lowest node at y = 0.193 m (5e5 Pa s: 6.9e-4, 90 m/s, 570, 200, -24 m/s, 0.189 m)
  test_support::expect_sound(f.run, 2e-3, 3.0 * 50.0);
  EXPECT_GE(f.broken, 400u);
  EXPECT_GE(f.pieces_under_plate, 100u);
  // punching through: below the beam's mid-height (0.205 m) and still fast
  EXPECT_LT(f.weight_lowest, 0.205);
  EXPECT_LT(f.weight_speed_end, -10.0);
}
