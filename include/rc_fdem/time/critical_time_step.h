#pragma once

#include <rc_fdem/bulk/triangle_set.h>
#include <rc_fdem/joints/joint_set.h>
#include <rc_fdem/time/nodal_state.h>

#include <vector>

namespace rc_fdem
{
  /** The stable time step and what limits it. */
  struct CriticalTimeStep
  {
    double       dt_critical;     // s
    double       omega_max;       // rad/s, bound on the highest natural frequency
    unsigned int limiting_node;   // where the bound is reached
    bool         limited_by_joint;
    bool         limited_by_force_passes = false;
    double       damping_factor          = 1.0; // dt_critical / (2 / omega_max): the viscous term's share
  };

  /**
   * Stable step of the central-difference scheme, dt_c = (2 / omega) (sqrt(1 + xi^2) - xi),
   * from a Gershgorin bound on the eigenvalues of M^-1 K at each node: the absolute
   * row sums of the linearised stiffness of the node's triangle and of its joints
   * (stiffness per unit area `joint_normal_stiffness`, `joint_tangential_stiffness`),
   * divided by the node's mass. The viscous term enters through the same bound on
   * M^-1 C (xi = c / (2 omega)). Because Gershgorin bounds omega from above, the
   * step is on the safe side (see doc/theory/time_integration.md).
   * `extra_stiffness`, if given, is a bound per node (N/m) on the row sum that the
   * force passes add (contact penalty, bars), the same in x and y.
   */
  CriticalTimeStep
  critical_time_step(const bulk::TriangleSet   &triangles,
                     const joints::JointSet    &joints,
                     const std::vector<double> &joint_normal_stiffness,
                     const std::vector<double> &joint_tangential_stiffness,
                     const NodalState          &state,
                     const std::vector<double> &reference_x,
                     const std::vector<double> &reference_y,
                     const std::vector<double> *extra_stiffness = nullptr);
} // namespace rc_fdem
