#pragma once
// Saving and loading the plain state structs of a model (no class of their own to
// carry save/load): the nodal state and the concrete joint groups.

#include <rc_fdem/checkpoint/checkpoint_file.h>
#include <rc_fdem/joints/concrete_joint_group.h>
#include <rc_fdem/time/nodal_state.h>

#include <string>
#include <vector>

namespace rc_fdem::checkpoint
{
  /** Positions, half-step velocities and last forces; masses are rebuilt from the scene. */
  void
  save_nodal_state(CheckpointWriter &file, const std::string &prefix, const NodalState &state);
  /** `state` must have the node count of the checkpoint (built from the same mesh). */
  void
  load_nodal_state(const CheckpointReader &file, const std::string &prefix, NodalState &state);

  /**
   * The live joints (compacted as joints broke), their points, the broken joints and
   * the work done; the law's parameters and switches are rebuilt from the scene.
   */
  void
  save_joint_groups(CheckpointWriter &file, const std::string &prefix,
                    const std::vector<joints::ConcreteJointGroup> &groups);
  void
  load_joint_groups(const CheckpointReader &file, const std::string &prefix,
                    std::vector<joints::ConcreteJointGroup> &groups);
} // namespace rc_fdem::checkpoint
