#pragma once

#include <rc_fdem/joints/aggregate_interlock.h>
#include <rc_fdem/joints/concrete_joint_group.h>
#include <rc_fdem/time/force_pass.h>

#include <string>
#include <vector>

namespace rc_fdem::joints
{
  /**
   * Aggregate interlock (aggregate_interlock.h) across the broken joints of the
   * fracture groups (attached by the solver) whose material asks for it
   * (`ConcreteJointGroup::aggregate_interlock`, with the group's `interlock` constants). A joint is taken up the step after it
   * broke, with its spring unstressed, and carries shear at its two Gauss points on
   * the joint's own tangential penalty p_t / h (so the stable time step, which counts
   * every joint's penalty, still holds). It is let go for good once its faces are
   * more than the aggregate size apart at both points. Serial, in the order the
   * joints broke: the same sums on any number of threads. A scene without interlock
   * does not build this pass.
   */
  class AggregateInterlockPass final : public ForcePass
  {
  public:
    /** n_triangles: of the mesh, for the per-triangle output. */
    explicit AggregateInterlockPass(unsigned int n_triangles);

    void
    add_forces(const NodalState &state, NodalLoads &loads, double time, double dt,
               bool with_energy) override;
    double
    stored_energy() const override
    {
      return stored;
    }
    double
    dissipated_energy() const override
    {
      return work - stored;
    }

    /** Joints broken in the last step get their interlock springs. */
    void
    follow_fracture(const NodalState &state) override;

    bool
    follows_fracture() const override
    {
      return true;
    }

    std::string
    effect_name() const override
    {
      return "aggregate interlock";
    }

    void
    history_names(std::vector<std::string> &names) const override;
    void
    history_values(std::vector<double> &values) const override;
    void
    save(checkpoint::CheckpointWriter &file, const std::string &prefix) const override;
    void
    load(const checkpoint::CheckpointReader &file, const std::string &prefix) override;
    std::string
    report() const override;
    void
    cell_fields(std::vector<std::pair<std::string, std::vector<double>>> &fields) const override;
    void
    attach_fracture_groups(std::vector<ConcreteJointGroup> &groups) override;

    /** Broken joints carrying interlock now. */
    unsigned int
    n_active() const
    {
      return node_a0.size();
    }
    /** Largest |shear stress| over the active points at the last pass, Pa. */
    double
    largest_shear() const;
    /** Sum over active joints of the shear force along each joint's tangent at the last pass, N (sign: on side A). */
    double
    total_shear_force() const;

  private:
    void
    take_up_broken_joints(const NodalState &state);
    void
    let_go_of_separated_joints();

    unsigned int                     n_triangles;
    std::vector<ConcreteJointGroup> *fracture_groups = nullptr;
    std::vector<unsigned int> taken_up; // per group: broken joints looked at so far

    // active joints, structure-of-arrays, in the order they were taken up
    std::vector<unsigned int>   node_a0, node_a1, node_b0, node_b1, group;
    std::vector<double>         half_area, stiffness; // m^2 per point; p_t / h, Pa/m
    std::vector<InterlockPoint> points;               // 2 per joint
    std::vector<unsigned char>  separated;            // both points farther apart than a

    double        work = 0.0, stored = 0.0; // J: work done on the springs; stored in them
    unsigned long n_taken_up = 0, n_let_go = 0;
  };
} // namespace rc_fdem::joints
