#pragma once

#include <rc_fdem/time/force_pass.h>

#include <vector>

namespace rc_fdem::loading
{
  /**
   * Mass-proportional damping f = -alpha m v on every node, switched on and off by an
   * impact sequence (dynamic relaxation of the beam to its residual state between
   * impacts). Off, a step costs one test. Its work is kept apart from the force passes'
   * energies (stored_energy() and dissipated_energy() are 0): the sequence books it as
   * the ledger's own term 'settling', so that the residual stays honest.
   *
   * The work of the force of one step over that step is f(n) . v(n + 1/2) dt, with
   * v(n + 1/2) the velocities the next call sees: booked exactly at the next call.
   */
  class SettlingDamping : public ForcePass
  {
  public:
    explicit SettlingDamping(unsigned int n_nodes);

    /** alpha [1/s]; 0: off. */
    void
    set_coefficient(double alpha);
    double
    coefficient() const
    {
      return alpha;
    }

    void
    add_forces(const NodalState &state, NodalLoads &loads, double time, double dt,
               bool with_energy) override;
    double
    stored_energy() const override
    {
      return 0.0;
    }
    double
    dissipated_energy() const override
    {
      return 0.0;
    }

    std::string
    effect_name() const override
    {
      return "settling damping (between impacts)";
    }

    void
    history_names(std::vector<std::string> &) const override
    {}
    void
    history_values(std::vector<double> &) const override
    {}

    void
    save(checkpoint::CheckpointWriter &file, const std::string &prefix) const override;
    void
    load(const checkpoint::CheckpointReader &file, const std::string &prefix) override;

    /** Work the damping removed up to x(n) of the last call, J (positive). */
    double
    removed_energy() const
    {
      return removed;
    }

  private:
    double              alpha   = 0.0;
    bool                pending = false; // forces of the last call still to be booked
    std::vector<double> last_fx, last_fy;
    double              removed = 0.0;
  };
} // namespace rc_fdem::loading
