#pragma once

#include <rc_fdem/checkpoint/checkpoint_file.h>

#include <string>

namespace rc_fdem::checkpoint
{
  /**
   * A part of the program whose state changes during a run and shapes what comes
   * next (a force pass, the solver, an output writer). save() writes everything that
   * influences the future trajectory or output under its own group `prefix`; load()
   * restores it into an object built from the same scene and mesh. Called once per
   * checkpoint or restart, never in the time loop. Fixed data built from the scene
   * (laws, topology, masses) are not saved: the restarted run builds them again.
   */
  class Stateful
  {
  public:
    virtual ~Stateful() = default;

    virtual void
    save(CheckpointWriter &file, const std::string &prefix) const = 0;

    /** Throws CheckpointError if the stored state does not fit this object. */
    virtual void
    load(const CheckpointReader &file, const std::string &prefix) = 0;
  };
} // namespace rc_fdem::checkpoint
