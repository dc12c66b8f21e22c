#pragma once

#include <rc_fdem/time/nodal_state.h>

#include <vector>

namespace rc_fdem::loading
{
  /** An axis-aligned box where a body is to be placed: x from x_min to x_max, y from `bottom` up by `height`. */
  struct PlacementBox
  {
    double x_min = 0.0, x_max = 0.0, bottom = 0.0, height = 0.0;
  };

  /**
   * The lowest bottom, at or above `box.bottom`, at which no node but the body's own
   * (`own`, sorted) lies within `gap` of the box: a drop-weight placed for its next
   * impact must not start inside a fragment that an earlier impact threw up (its contact
   * penalty would push the two apart at thousands of m/s; doc/impact_sequences.md).
   */
  double
  clear_bottom(const NodalState &state, const std::vector<unsigned int> &own, const PlacementBox &box, double gap);
} // namespace rc_fdem::loading
