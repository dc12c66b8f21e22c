// Where a drop-weight may start: above its plate by the gap, and above every fragment
// that lies in its place (loading::clear_bottom).
// ctest-labels: unit sequence
#include <rc_fdem/loading/placement.h>

#include <gtest/gtest.h>

using namespace rc_fdem;

namespace
{
  NodalState
  nodes(const std::vector<std::pair<double, double>> &points)
  {
    NodalState s;
    s.resize(points.size());
    for (unsigned int i = 0; i < points.size(); ++i)
      s.x[i] = points[i].first, s.y[i] = points[i].second;
    return s;
  }

  const loading::PlacementBox box{-0.15, 0.15, 0.43, 0.2}; // a 300 x 200 mm weight, 1 mm above a plate top at 0.429
  constexpr double            gap = 0.001;
} // namespace

TEST(Placement, AnEmptyPlaceKeepsTheGap)
{
  // the plate's top, a node beside the footprint, the weight's own nodes where it will be
  const NodalState s = nodes({{0.0, 0.429}, {0.2, 0.5}, {0.0, 0.43}, {0.1, 0.6}});
  EXPECT_EQ(loading::clear_bottom(s, {2, 3}, box, gap), box.bottom);
}

TEST(Placement, AFragmentInThePlaceLiftsTheWeightAboveIt)
{
  // a fragment's node inside the box, and a second one that the first raise brings inside
  const NodalState s = nodes({{0.0, 0.429}, {0.13, 0.52}, {-0.1, 0.70}, {0.0, 0.95}});
  EXPECT_DOUBLE_EQ(loading::clear_bottom(s, {}, box, gap), 0.70 + gap);
  // the node at 0.95 is 0.25 above the second raise's top (0.901 + gap): left alone
  const NodalState low = nodes({{0.0, 0.429}, {0.149, 0.44}});
  EXPECT_DOUBLE_EQ(loading::clear_bottom(low, {}, box, gap), 0.44 + gap);
  // within the gap of the box's side counts; beyond it does not
  EXPECT_DOUBLE_EQ(loading::clear_bottom(nodes({{0.1505, 0.5}}), {}, box, gap), 0.5 + gap);
  EXPECT_EQ(loading::clear_bottom(nodes({{0.152, 0.5}}), {}, box, gap), box.bottom);
}
