#include <rc_fdem/loading/placement.h>

#include <algorithm>

namespace rc_fdem::loading
{
  double
  clear_bottom(const NodalState &state, const std::vector<unsigned int> &own, const PlacementBox &box, const double gap)
  {
    std::vector<unsigned int> in_footprint; // the other nodes within gap of the box's sides
    for (unsigned int i = 0, next_own = 0; i < state.n_nodes(); ++i)
      {
        if (next_own < own.size() && own[next_own] == i)
          {
            ++next_own;
            continue;
          }
        if (state.x[i] > box.x_min - gap && state.x[i] < box.x_max + gap)
          in_footprint.push_back(i);
      }
    // raise the box above each node inside it until none is; every raise is upward, so
    // the loop ends (at most once per node)
    double bottom = box.bottom;
    for (bool raised = true; raised;)
      {
        raised = false;
        for (const unsigned int i : in_footprint)
          if (const double y = state.y[i]; y > bottom - gap && y < bottom + box.height + gap && y + gap > bottom)
            bottom = y + gap, raised = true;
      }
    return bottom;
  }
} // namespace rc_fdem::loading
