// The Toronto beam SS2a (Saatci & Vecchio 2009, stirrups every 150 mm) as a plane model
// loaded slowly at midspan (tests/scenes/saatci_static/ss2a.prm, half the beam by
// symmetry, coarse mesh), the steels as given, aggregate interlock across broken joints.
// The beam fails in flexure, as the real one: the bottom bars yield and the load holds
// while they strain on. Asserted: cracking, first yield and capacity within 10 % of the
// hand section analysis (doc/verification_rebar.md section 3), the failure mode, the
// ledger. SS3a is rebar_beam_flexure_test.cc and the paper's model (no interlock, a shear
// failure) rebar_beam_paper_model_test.cc, so that ctest runs them in parallel.
// ctest-labels: rebar verification
#include <gtest/gtest.h>

#include "rebar_beam.h"

using namespace rc_fdem;
using namespace rc_fdem::test_support;

TEST(RebarBeam, SaatciSS2aYieldsInFlexure)
{
  const auto r = load_beam("ss2a.prm", hand_ss2a);
  ASSERT_GT(r.cracking, 0.0) << "no crack";
  // measured within 4 % (doc/verification_rebar.md 3); 10 % leaves room for mesh-level changes
  expect_flexural_cracking_and_capacity(r, hand_ss2a, 0.10);
  expect_flexural_yield(r, hand_ss2a, 0.10);
}
