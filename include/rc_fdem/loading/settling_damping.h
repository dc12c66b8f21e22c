#pragma once

#include <rc_fdem/checkpoint/stateful.h>
#include <rc_fdem/time/nodal_state.h>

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
   *  - viscous: mass-proportional damping f = -alpha m v on every free node. The solver
   *    applies it inside its triangle pass (SolverParts::mass_damping_rate points at
   *    rate()), in the sum where the force passes' loads enter; the sequence books the
   *    work of each step (book_viscous_work(), from ExplicitSolver::mass_damping_work()).
   *    A pass of its own over every node, on the thread of the force passes, cost that
   *    thread a read of every velocity the other cores had written (doc/performance.md).
   *  - kinetic: kinetic damping (Cundall; Barnes): the motion is free, and at each peak
   *    of the model's kinetic energy (the first step after which it has fallen) every
   *    free node's velocity is set to zero (reset_at_kinetic_peak(), called by the
   *    sequence after each step; the kinetic energy taken is booked at once). At a peak
   *    of the slowest mode all of its energy is kinetic, so one reset removes it; no
   *    coefficient is needed, and a beam whose cracks have made it soft is not held
   *    back by a damping chosen for the uncracked one.
   * The work of either form is the ledger's own term 'settling' (the sequence books
   * it), so that the residual stays honest.
   */
  class SettlingDamping : public checkpoint::Stateful
  {
  public:
    /** Viscous settling, alpha [1/s]; 0: off. */
    void
    switch_on_viscous(double alpha);
    /** Kinetic damping (the kinetic-energy peak detection starts afresh). */
    void
    switch_on_kinetic();
    void
    switch_off();

    /** The viscous form's rate alpha, 1/s (0: off), for the solver to read at each step. */
    const double *
    rate() const
    {
      return &alpha;
    }

    /** Books the energy the viscous form took in a step, J (>= 0). */
    void
    book_viscous_work(const double work)
    {
      removed += work;
    }

    /**
     * Kinetic form, after a step (the velocities are v(n + 1/2)): if the kinetic energy
     * of the free directions has fallen since the last call, sets their velocities to
     * zero and books that energy as removed; true if it did. Does nothing otherwise.
     */
    bool
    reset_at_kinetic_peak(NodalState &state, double dt);

    void
    save(checkpoint::CheckpointWriter &file, const std::string &prefix) const override;
    void
    load(const checkpoint::CheckpointReader &file, const std::string &prefix) override;

    /** Work the damping removed up to the last step, J (positive). */
    double
    removed_energy() const
    {
      return removed;
    }

  private:
    double alpha               = 0.0;
    bool   kinetic             = false;
    double last_kinetic_energy = 0.0; // J, of the free nodes at the last call
    double removed             = 0.0;
  };
} // namespace rc_fdem::loading
