// The Toronto beam SS2a of rebar_beam_test.cc with the bars pulling out in bond zones
// (tests/scenes/saatci_static/ss2a_bond_zones.prm: 'Crack spacing = 0.18', 'Pull-out zone
// = crack spacing', doc/theory/reinforcement.md 5.9). With every crossing a crack of its own
// the beam reaches first yield at 1.8 times the fully cracked section's deflection
// P L^3 / (48 E_c I_cr) at that load (rebar_beam_test.cc prints it): the openings along the
// bar add up while its strain at each crack stays that of one narrow crack. With the bond
// zones it must yield, in flexure, near the cracked section's deflection (0.8 to 1.5 times:
// the concrete between the cracks stiffens the beam, the slip at the cracks softens it).
// Measured (session 20): first yield -0.5 % at 9.75 mm = 1.37 times, capacity +7.4 %.
// ctest-labels: rebar verification
#include <gtest/gtest.h>

#include "rebar_beam.h"

using namespace rc_fdem;
using namespace rc_fdem::test_support;

TEST(RebarBeam, SaatciSS2aWithBondZonesYieldsNearTheCrackedSectionDeflection)
{
  const auto r = load_beam("ss2a_bond_zones.prm", hand_ss2a);
  ASSERT_GT(r.cracking, 0.0) << "no crack";
  expect_flexural_cracking_and_capacity(r, hand_ss2a, 0.10);
  expect_flexural_yield(r, hand_ss2a, 0.10);
  EXPECT_GT(cracked_section_ratio(r, hand_ss2a), 0.8);
  EXPECT_LT(cracked_section_ratio(r, hand_ss2a), 1.5);
}
