#pragma once

#include <rc_fdem/time/force_pass.h>

#include <vector>

namespace rc_fdem::loading
{
  /**
   * Kinetic energy of the half-step velocities, J, summed in node order (the same on any
   * thread count); `free_directions_only`: without the fixed and prescribed directions
   * (inverse mass 0), whose motion no settling can take.
   */
  double
  kinetic_energy(const NodalState &state, bool free_directions_only);

  /**
   * Dynamic relaxation of the beam to its residual state between impacts, switched on
   * and off by an impact sequence, in one of two forms:
   *  - viscous: mass-proportional damping f = -alpha m v on every free node;
   *  - kinetic: kinetic damping (Cundall; Barnes): the motion is free, and at each peak
   *    of the model's kinetic energy (the first step after which it has fallen) every
   *    free node's velocity is set to zero (reset_at_kinetic_peak(), called by the
   *    sequence after each step; the kinetic energy taken is booked at once). At a peak
   *    of the slowest mode all of its energy is kinetic, so one reset removes it; no
   *    coefficient is needed, and a beam whose cracks have made it soft is not held
   *    back by a damping chosen for the uncracked one.
   * Off, a step costs one test. Its work is kept apart from the force passes'
   * energies (stored_energy() and dissipated_energy() are 0): the sequence books it as
   * the ledger's own term 'settling', so that the residual stays honest.
   *
   * The work of the viscous force of one step over that step is f(n) . v(n + 1/2) dt,
   * with v(n + 1/2) the velocities the next call sees: booked exactly at the next call.
   * The kinetic energy is summed serially in node order: the same on any thread count.
   */
  class SettlingDamping : public ForcePass
  {
  public:
    explicit SettlingDamping(unsigned int n_nodes);

    /** Viscous settling, alpha [1/s]; 0: off. */
    void
    switch_on_viscous(double alpha);
    /** Kinetic damping (the kinetic-energy peak detection starts afresh). */
    void
    switch_on_kinetic();
    void
    switch_off();

    /**
     * Kinetic form, after a step (the velocities are v(n + 1/2)): if the kinetic energy
     * of the free directions has fallen since the last call, sets their velocities to
     * zero and books that energy as removed; true if it did. Does nothing otherwise.
     */
    bool
    reset_at_kinetic_peak(NodalState &state, double dt);

    /**
     * Books the work of the last step's viscous force now, from the velocities after
     * that step (what the next add_forces() would book): for a stage that ends here.
     */
    void
    book_pending_work(const NodalState &state, double dt);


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
    bool                kinetic = false;
    double              last_kinetic_energy = 0.0; // J, of the free nodes at the last call
    bool                pending = false; // forces of the last call still to be booked
    std::vector<double> last_fx, last_fy;
    double              removed = 0.0;
  };
} // namespace rc_fdem::loading
