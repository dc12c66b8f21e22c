#pragma once

#include <rc_fdem/bulk/triangle_set.h>
#include <rc_fdem/joints/joint_set.h>
#include <rc_fdem/time/nodal_state.h>

#include <array>
#include <vector>

namespace rc_fdem
{
  /**
   * A stiffness k g g^T on the components of up to six nodes: the axial stiffness of a
   * bar element (g: its elongation per nodal displacement), or one direction of a bar
   * joint's penalty (g: the gap between its two crossing points along that direction).
   */
  struct RankOneStiffness
  {
    unsigned int                n_nodes = 0;
    std::array<unsigned int, 6> node{};
    std::array<double, 6>       gx{}, gy{}; // the x and y components of g at each node
    double                      k = 0.0;    // N/m
  };

  /** The stable time step and what limits it. */
  struct CriticalTimeStep
  {
    enum class Limit
    {
      triangle,    // a triangle's stiffness and viscosity
      joint,       // a joint's penalty
      bar,         // a bar element or a bar joint
      force_passes // the per-node bound of contact
    };

    double       dt_critical;   // s, the element-by-element bound
    unsigned int limiting_node; // a node of the element that sets it
    Limit        limit;
    double       damping_factor = 1.0; // at that element: dt_critical / the same bound without viscosity
    double       dt_row_sum     = 0.0; // s, the per-node (Gershgorin) bound it improves on
    unsigned int mass_splits    = 0;   // rounds of the mass split that improved the bound

    bool
    limited_by_joint() const
    {
      return limit == Limit::joint;
    }
  };

  /**
   * Stable step of the leapfrog with the viscous force at the last half step: the
   * largest dt with M - (dt / 2) C - (dt^2 / 4) K positive definite (lumped M,
   * linearised stiffness K and viscosity C at the reference state; for one damped
   * oscillator this is dt = (2 / omega)(sqrt(1 + xi^2) - xi)).
   *
   * The condition is checked element by element: the mass of every node component is
   * split among the elements that act on it (its triangle, its joints, the bars'
   * `rank_one` terms, and a diagonal term `extra_stiffness`), and if every element satisfies the
   * condition with its share of the mass, so does the sum. Each element's limit is
   * found exactly (bisection on a Cholesky test of its 6 x 6 or 8 x 8 matrix), and the
   * shares are moved from elements with a margin to those that set the limit, a few
   * rounds, keeping the best. The first split, in proportion to the row sums, gives at
   * least the per-node Gershgorin bound (`dt_row_sum`), so the result is never below
   * it and always on the safe side (doc/theory/time_integration.md).
   *
   * `extra_stiffness`, if given, is a bound per node (N/m) on the row sum that a force
   * pass adds (the contact penalty), the same in x and y. `n_threads` only
   * shares the work: the result is the same on any number.
   */
  CriticalTimeStep
  critical_time_step(const bulk::TriangleSet   &triangles,
                     const joints::JointSet    &joints,
                     const std::vector<double> &joint_normal_stiffness,
                     const std::vector<double> &joint_tangential_stiffness,
                     const NodalState          &state,
                     const std::vector<double> &reference_x,
                     const std::vector<double> &reference_y,
                     const std::vector<double>           *extra_stiffness = nullptr,
                     const std::vector<RankOneStiffness> *rank_one        = nullptr,
                     unsigned int                         n_threads       = 1);
} // namespace rc_fdem
