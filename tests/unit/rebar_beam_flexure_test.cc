// The Toronto beam SS3a (stirrups every 100 mm; tests/scenes/saatci_static/ss3a.prm) loaded
// slowly at midspan, the steels as given, aggregate interlock across broken joints, every
// pass the application builds. As SS2a (rebar_beam_test.cc) it fails in flexure. Asserted:
// cracking, first yield and capacity within 10 % of the hand section analysis
// (doc/verification_rebar.md section 3), the failure mode, the ledger.
// ctest-labels: rebar verification
#include <gtest/gtest.h>

#include "rebar_beam.h"

using namespace rc_fdem;
using namespace rc_fdem::test_support;

TEST(RebarBeam, SaatciSS3aYieldsInFlexure)
{
  const auto r = load_beam("ss3a.prm", hand_ss3a);
  ASSERT_GT(r.cracking, 0.0) << "no crack";
  // measured within 4 % (doc/verification_rebar.md 3); 10 % leaves room for mesh-level changes
  expect_flexural_cracking_and_capacity(r, hand_ss3a, 0.10);
  expect_flexural_yield(r, hand_ss3a, 0.10);
}
