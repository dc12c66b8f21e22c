#include <rc_fdem/joints/concrete_joint_pass.h>

namespace rc_fdem::joints
{
  namespace
  {
    template <bool shear, bool rate>
    void
    select(ConcreteJointGroup &g)
    {
      g.pass             = &concrete_joint_pass<shear, rate, false>;
      g.pass_with_energy = &concrete_joint_pass<shear, rate, true>;
    }
  } // namespace

  void
  ConcreteJointGroup::select_passes()
  {
    if (shear_softening)
      strain_rate_effect ? select<true, true>(*this) : select<true, false>(*this);
    else
      strain_rate_effect ? select<false, true>(*this) : select<false, false>(*this);
  }

  unsigned int
  ConcreteJointGroup::n_damaged() const
  {
    unsigned int n = 0;
    for (unsigned int j = 0; j < joints.n_joints; ++j)
      n += points.damage[2 * j] > 0.0 || points.damage[2 * j + 1] > 0.0;
    return n;
  }

  JointDamageMode
  joint_damage_mode(const ConcreteJointState &first, const ConcreteJointState &second)
  {
    const JointDamageMode m0 = damage_mode(first), m1 = damage_mode(second);
    if (m0 == m1 || m1 == JointDamageMode::intact)
      return m0;
    if (m0 == JointDamageMode::intact)
      return m1;
    return JointDamageMode::mixed;
  }

  unsigned int
  remove_broken_joints(ConcreteJointGroup &g, EdgeForceSlots &slots, const NodalState &state,
                       const double time, const unsigned long step)
  {
    JointSet    &J    = g.joints;
    unsigned int kept = 0;
    for (unsigned int j = 0; j < J.n_joints; ++j)
      {
        if (is_removable(g.points, j))
          {
            const unsigned int a0 = J.node_a0[j], a1 = J.node_a1[j], b0 = J.node_b0[j], b1 = J.node_b1[j];
            g.broken.push_back({g.mesh_joint[j], a0, a1, b0, b1, time, step,
                                0.25 * (state.x[a0] + state.x[a1] + state.x[b0] + state.x[b1]),
                                0.25 * (state.y[a0] + state.y[a1] + state.y[b0] + state.y[b1]),
                                joint_damage_mode(g.points.law(2 * j), g.points.law(2 * j + 1)),
                                J.area[j], J.element_size[j]});
            for (const unsigned int s : {J.slot_a0[j], J.slot_a1[j], J.slot_b0[j], J.slot_b1[j]})
              slots.fx[s] = 0.0, slots.fy[s] = 0.0;
            continue;
          }
        if (kept != j)
          {
            J.node_a0[kept] = J.node_a0[j], J.node_a1[kept] = J.node_a1[j];
            J.node_b0[kept] = J.node_b0[j], J.node_b1[kept] = J.node_b1[j];
            J.slot_a0[kept] = J.slot_a0[j], J.slot_a1[kept] = J.slot_a1[j];
            J.slot_b0[kept] = J.slot_b0[j], J.slot_b1[kept] = J.slot_b1[j];
            J.area[kept] = J.area[j], J.element_size[kept] = J.element_size[j];
            g.mesh_joint[kept] = g.mesh_joint[j];
            g.points.move(2 * j, 2 * kept), g.points.move(2 * j + 1, 2 * kept + 1);
          }
        ++kept;
      }
    const unsigned int removed = J.n_joints - kept;
    J.n_joints = kept;
    for (auto *v : {&J.node_a0, &J.node_a1, &J.node_b0, &J.node_b1, &J.slot_a0, &J.slot_a1,
                    &J.slot_b0, &J.slot_b1, &g.mesh_joint})
      v->resize(kept);
    J.area.resize(kept), J.element_size.resize(kept), g.points.truncate(2 * kept);
    return removed;
  }
} // namespace rc_fdem::joints
