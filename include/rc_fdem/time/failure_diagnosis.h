#pragma once

// What a run that fails reports about where it failed (doc/verification_stability.md):
// the fastest node, the most inverted triangle and the concrete joint point holding the
// most recoverable energy, each with its place in the reference configuration and, for
// the joint, its law state. Read-only and serial: called once, when a run stops.

#include <rc_fdem/bulk/triangle_set.h>
#include <rc_fdem/joints/concrete_joint_group.h>
#include <rc_fdem/time/nodal_state.h>

#include <string>
#include <vector>

namespace rc_fdem
{
  /** Per-node and per-element extremes of a state, for the failure message and summary. */
  struct StateExtremes
  {
    double       largest_speed = 0.0; // m/s
    unsigned int fastest_node  = 0;
    unsigned int n_inverted    = 0;   // triangles with det F <= 0
    double       smallest_jacobian = 1.0; // det F of the most distorted triangle
    unsigned int most_distorted    = 0;   // its triangle index
  };

  /** Speeds and triangle Jacobians of the state (serial, O(nodes + triangles)). */
  StateExtremes
  find_state_extremes(const bulk::TriangleSet &triangles, const NodalState &state);

  /**
   * A few lines naming the fastest node (its triangle and reference position), the most
   * distorted triangle and the joint point of largest recoverable energy with its state.
   */
  std::string
  describe_failure_site(const bulk::TriangleSet &triangles, const NodalState &state,
                        const std::vector<double> &reference_x, const std::vector<double> &reference_y,
                        const std::vector<joints::ConcreteJointGroup> *fracture_groups);
} // namespace rc_fdem
