#pragma once

#include <rc_fdem/checkpoint/stateful.h>

#include <vector>

namespace rc_fdem::loading
{
  /**
   * The velocity of a displacement signal over a sliding window, (u(t) - u(t - T)) / T,
   * from a ring of its last values, one per step: the slow motion of a probe, without the
   * ringing above about 1 / T (a mode of period T or shorter moves the window's ends by no
   * more than its displacement amplitude, v / omega).
   */
  class WindowedVelocity : public checkpoint::Stateful
  {
  public:
    /** A window of `steps` steps of `dt` each (at least one). */
    WindowedVelocity(unsigned int steps, double dt);

    /** Starts the window afresh at rest at `u`: the signal had this value for a whole window. */
    void
    restart(double u);

    /** The value of this step. */
    void
    push(double u);

    /** (the newest value - the oldest) / window, in the signal's units per second. */
    double
    velocity() const
    {
      return (newest - ring[position]) / window;
    }

    void
    save(checkpoint::CheckpointWriter &file, const std::string &prefix) const override;
    void
    load(const checkpoint::CheckpointReader &file, const std::string &prefix) override;

  private:
    std::vector<double> ring; // the last values, the oldest at `position`
    unsigned int        position = 0;
    double              newest   = 0.0;
    double              window;   // s
  };
} // namespace rc_fdem::loading
