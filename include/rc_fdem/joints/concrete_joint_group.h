#pragma once

#include <rc_fdem/joints/aggregate_interlock.h>
#include <rc_fdem/joints/concrete_joint_law.h>
#include <rc_fdem/joints/concrete_joint_points.h>
#include <rc_fdem/joints/dynamic_increase_factor.h>
#include <rc_fdem/joints/edge_force_slots.h>
#include <rc_fdem/joints/joint_set.h>
#include <rc_fdem/time/nodal_state.h>

#include <string>
#include <vector>

namespace rc_fdem::joints
{
  /** A joint that broke: where, when and how; its faces are free from then on. */
  struct BrokenJoint
  {
    unsigned int    mesh_joint;          // index into mesh::DiscreteMesh::joints
    unsigned int    node_a0, node_a1, node_b0, node_b1;
    double          time;                // s, start of the step in which it broke
    unsigned long   step;
    double          x, y;                // midpoint of the joint when it broke, m
    JointDamageMode mode;
    double          area, element_size;  // of the joint: m^2 (edge x thickness), m
  };

  struct ConcreteJointGroup;

  /** Per-block results of a concrete joint pass, summed in block order by the solver. */
  struct ConcretePassBlock
  {
    double       work        = 0.0; // work done on the joints in this step, J
    double       recoverable = 0.0; // recoverable energy at the pass positions, J (energy passes)
    unsigned int n_broken    = 0;   // joints whose two points are broken
  };

  using ConcretePass = ConcretePassBlock (*)(unsigned int begin, unsigned int end,
                                             ConcreteJointGroup &group, const NodalState &state,
                                             EdgeForceSlots &slots, double dt);

  /**
   * The joints of the bodies of one fracturing material: fixed data of the live
   * joints (compacted when joints break), two points per joint (index 2 j + p), the
   * law's parameters and the switches of the scene, turned into a choice of pass
   * (a template instance) once at set-up.
   */
  struct ConcreteJointGroup
  {
    std::string             material_name;
    ConcreteJointParameters law{};
    TensileDifParameters    dif{};
    double                  max_factor_rate = 0.0; // 1/s; per step at most this x dt
    bool                    shear_softening = true, strain_rate_effect = false;
    bool                    aggregate_interlock = false; // its broken joints interlock
    AggregateInterlockParameters interlock{};

    JointSet                        joints;     // live joints only
    std::vector<unsigned int>       mesh_joint; // per live joint: index into the mesh's joints
    ConcreteJointPoints             points;     // 2 per live joint
    std::vector<BrokenJoint>        broken;     // in the order they broke

    ConcretePass pass = nullptr, pass_with_energy = nullptr;
    double       work = 0.0; // total work done on the joints of this group so far, J

    /** Chooses the pass instances for the switches; call after setting them. */
    void
    select_passes();

    /** Live joints with damage > 0 at one of their points. */
    unsigned int
    n_damaged() const;
  };

  /**
   * A joint leaves the loop when both its points are broken and its faces are apart
   * along the whole edge: the opening, linear along the edge, is not negative at either
   * end. (Open at the two Gauss points but crossed near an end, the two triangles
   * would still overlap, and contact would find them deep in each other.)
   */
  inline bool
  is_removable(const double first_damage, const double first_opening, const double second_damage,
               const double second_opening) noexcept
  {
    if (!(first_damage >= 1.0) || !(second_damage >= 1.0)) // is_broken()
      return false;
    // points at t0 = 1 - w0 and t1 = w0 along the edge from its first end
    const double t0 = 1.0 - gauss_weight_first_end[0], t1 = 1.0 - gauss_weight_first_end[1];
    const double slope = (second_opening - first_opening) / (t1 - t0);
    return first_opening - t0 * slope >= 0.0 && second_opening + (1.0 - t1) * slope >= 0.0;
  }

  inline bool
  is_removable(const ConcreteJointPoint &first, const ConcreteJointPoint &second) noexcept
  {
    return is_removable(first.law.damage, first.opening, second.law.damage, second.opening);
  }

  /** is_removable() of joint j of `points`. */
  inline bool
  is_removable(const ConcreteJointPoints &points, const std::size_t j) noexcept
  {
    return is_removable(points.damage[2 * j], points.opening[2 * j], points.damage[2 * j + 1],
                        points.opening[2 * j + 1]);
  }

  /**
   * Removes the joints whose two points are broken and open (is_removable()) (stable order), records them in
   * `group.broken` with `time`, `step` and their current midpoint, and zeroes their
   * four edge slots so no stale force stays on the triangles. Serial. Returns the
   * number removed.
   */
  unsigned int
  remove_broken_joints(ConcreteJointGroup &group, EdgeForceSlots &slots, const NodalState &state,
                       double time, unsigned long step);

  /** The mode of a joint from its two points: the same for both, else mixed. */
  JointDamageMode
  joint_damage_mode(const ConcreteJointState &first, const ConcreteJointState &second);
} // namespace rc_fdem::joints
