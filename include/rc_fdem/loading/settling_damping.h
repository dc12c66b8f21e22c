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

  /** Momentum of the free directions and their masses (inverse mass > 0), summed in node order. */
  struct FreeMomentum
  {
    double px = 0.0, py = 0.0; // kg m/s
    double mx = 0.0, my = 0.0; // kg

    /** Kinetic energy of the centre of mass's motion, J. */
    double
    centre_of_mass_energy() const
    {
      return (mx > 0.0 ? 0.5 * px * px / mx : 0.0) + (my > 0.0 ? 0.5 * py * py / my : 0.0);
    }
  };

  FreeMomentum
  free_momentum(const NodalState &state);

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
   *    of the kinetic energy of the free nodes' centre of mass (the first step after
   *    which it has fallen) every free node's velocity is set to zero (after_step(),
   *    called by the sequence after each step; the kinetic energy taken is booked at
   *    once). The momentum changes by the external forces only (supports, gravity): the
   *    beam's slow modes carry it (a mode's share, its participation, falls with its
   *    order), the ringing of loose pieces and of the mesh does not, whose peaks of the
   *    total kinetic energy, used until session 23, came every few steps on a damaged beam
   *    and held the slow mode back like a heavy damping (doc/impact_sequences.md, session
   *    24). At a peak of the slowest mode all of its energy is kinetic, so one reset
   *    removes it; no coefficient is needed, and a beam whose cracks have made it soft is
   *    not held back by a damping chosen for the uncracked one. Flying debris carries
   *    momentum too; each reset takes it.
   * Either form may wait for the beam's free rebounds (`rebounds` > 0): it starts once
   * the beam's slow motion (the sequence gives the midspan probe's velocity over a
   * millisecond's window: debris does not move the probe, the ringing of the mesh is
   * averaged out), upward after the lift, has turned downward (the top of a rebound)
   * for the rebounds-th time.
   * The rebound is the beam's own motion, which closes the cracks the impact opened; a
   * settling from the lift stops it at its first kinetic peak, as no lightly damped beam
   * would.
   * The work of either form is the ledger's own term 'settling' (the sequence books
   * it), so that the residual stays honest.
   */
  class SettlingDamping : public checkpoint::Stateful
  {
  public:
    /**
     * Viscous settling, alpha [1/s]; 0: off. It starts after `rebounds` tops of the
     * beam's free rebounds (0: at once); between two tops the beam must have moved down
     * faster than `descent_speed` [m/s] (the window's velocity jitters about 0 at a top).
     */
    void
    switch_on_viscous(double alpha, unsigned int rebounds, double descent_speed = 0.0);
    /** Kinetic damping (the kinetic-energy peak detection starts afresh), after `rebounds` tops. */
    void
    switch_on_kinetic(unsigned int rebounds, double descent_speed = 0.0);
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
     * After a step (the velocities are v(n + 1/2)) of `dt`, with the beam's slow motion,
     * m/s upward (a probe's windowed velocity): while waiting for the rebound, starts the
     * form once that motion has turned from up to down. Kinetic form: if the centre-of-mass
     * kinetic energy has fallen since the last call, sets the free velocities to zero and
     * books their kinetic energy as removed; true if it did.
     */
    bool
    after_step(NodalState &state, double dt, double slow_velocity);

    /** Waiting for the end of the rebound (switched on, not yet acting). */
    bool
    waiting_for_rebound() const
    {
      return waiting != Waiting::no;
    }

    void
    save(checkpoint::CheckpointWriter &file, const std::string &prefix) const override;
    void
    load(const checkpoint::CheckpointReader &file, const std::string &prefix) override;

    /** Books the kinetic energy of nodes a force pass integrates, set at rest with the solver's. */
    void
    book_reset_of_own_nodes(const double energy)
    {
      removed += energy;
    }

    /** Work the damping removed up to the last step, J (positive). */
    double
    removed_energy() const
    {
      return removed;
    }

  private:
    enum class Waiting : unsigned int
    {
      no,         // acting (or off)
      for_rise,   // the beam does not yet move up
      for_descent, // it moves up: the rebound ends when it turns down
      for_fall     // past a top, with more to come: until it moves down faster than descent_speed
    };

    void
    switch_on(bool kinetic_form, double alpha, unsigned int rebounds, double descent_speed);
    void
    start_acting();

    double  alpha           = 0.0; // 1/s, acting
    double  waiting_alpha   = 0.0; // 1/s, once the rebound has ended
    bool    kinetic         = false;
    Waiting waiting         = Waiting::no;
    unsigned int tops_left  = 0;     // tops of rebounds still to pass while waiting
    double  fall_speed      = 0.0;   // m/s, the descent between two tops
    double  rise_speed      = 0.0;   // m/s, a rise: 0 after the lift, fall_speed after a fall
    double  last_peak_value = 0.0;   // J, the centre-of-mass energy at the last call
    bool    must_rise       = false; // after the rebound: no peak before the energy has risen
    double  removed         = 0.0;
  };
} // namespace rc_fdem::loading
