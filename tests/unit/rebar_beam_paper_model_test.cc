// The Toronto beam SS2a (Saatci & Vecchio 2009) as a plane model loaded slowly at
// midspan with the paper's model as specified (tests/scenes/saatci_static/ss2a_paper_model.prm:
// no aggregate interlock, a broken joint carries shear only by friction through contact).
// The model fails in shear (stirrups rupture across a diagonal crack) as the load reaches
// the flexural capacity, with the bottom bars just below their yield strain; the real
// beam is flexure-critical (doc/verification_rebar.md section 3 gives why). Asserted:
// cracking and capacity within 15 % of the hand section analysis, the failure mode
// (no yield, the load falls), and bars within 15 % of yield. With interlock, the same
// beam fails in flexure: rebar_beam_test.cc.
// ctest-labels: rebar verification
#include <gtest/gtest.h>

#include "rebar_beam.h"

using namespace rc_fdem;
using namespace rc_fdem::test_support;

TEST(RebarBeam, SaatciSS2aWithThePaperModelFailsInShearAtTheFlexuralCapacity)
{
  const auto r = load_beam("ss2a_paper_model.prm", hand_ss2a);
  ASSERT_GT(r.cracking, 0.0) << "no crack";
  expect_flexural_cracking_and_capacity(r, hand_ss2a);
  EXPECT_LT(r.yield, 0.0);                               // shear failure first
  EXPECT_GT(r.strain_at_capacity, 0.85 * yield_strain); // with the bars close to yield
  EXPECT_LT(r.final_load, 0.9 * r.capacity);            // and the load falls
}
