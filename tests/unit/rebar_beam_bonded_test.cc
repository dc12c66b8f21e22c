// The Toronto beam SS2a of rebar_beam_test.cc with its bars on their own nodes, tied to the
// concrete by bond-slip (tests/scenes/saatci_static/ss2a_bonded.prm, doc/theory/bonded_bars.md).
// Embedded, with every crossing a crack of its own, the beam reaches first yield at 1.8 times
// the fully cracked section's deflection P L^3 / (48 E_c I_cr) at that load: the slip law of
// an isolated crack, applied at nearly every edge of the tension zone, adds up along the bar.
// With bond along the bar the cracks take their spacing from the bond and the concrete
// between them carries tension: a real beam yields at about 0.8 to 1.0 times the cracked
// section's deflection. The hand section analysis gives cracking, yield and capacity.
// ctest-labels: rebar verification
#include <gtest/gtest.h>

#include "rebar_beam.h"

using namespace rc_fdem;
using namespace rc_fdem::test_support;

TEST(RebarBeam, SaatciSS2aWithBondedBarsYieldsAtTheCrackedSectionDeflection)
{
  const auto r = load_beam("ss2a_bonded.prm", hand_ss2a);
  ASSERT_GT(r.cracking, 0.0) << "no crack";
  expect_flexural_cracking_and_capacity(r, hand_ss2a, 0.10);
  expect_flexural_yield(r, hand_ss2a, 0.10);
  EXPECT_GT(cracked_section_ratio(r, hand_ss2a), 0.7);
  EXPECT_LT(cracked_section_ratio(r, hand_ss2a), 1.15);
}
