#pragma once

#include <rc_fdem/app/model.h>
#include <rc_fdem/app/scene.h>
#include <rc_fdem/checkpoint/stateful.h>
#include <rc_fdem/energy/energy_ledger.h>
#include <rc_fdem/loading/settling_damping.h>
#include <rc_fdem/loading/windowed_velocity.h>

#include <memory>
#include <string>
#include <vector>

namespace rc_fdem
{
  class ExplicitSolver;
}

namespace rc_fdem::app
{
  /** What one impact of a sequence gave (summary.json 'stages'). */
  struct StageResult
  {
    double       drop_mass = 0.0;            // kg
    double       start_time = 0.0, end_time = 0.0; // s, of the run
    unsigned long start_step = 0, end_step = 0;
    std::string  end_reason;                 // "at rest", "maximum duration", "end time", "failed"
    double       weight_lifted_at = -1.0;    // s of the run; < 0: not lifted
    double       settling_started_at = -1.0; // s of the run (the lift, or the top of the rebound); < 0: not started
    double       peak_midspan_displacement = 0.0; // m, downward positive
    double       time_of_peak = 0.0;         // s after the stage's start
    double       residual_midspan_displacement = 0.0; // m, downward positive, at the end
    double       peak_impact_force = 0.0;    // N, drop-weight on plate, downward positive
    double       peak_support_reaction = 0.0; // N, the largest of the supports' upward reactions
    // the same two as the test's load cells saw them: the largest mean over one of their
    // sampling intervals (ImpactSequence::load_cell_interval), from the exact impulses
    double       peak_impact_force_load_cell = 0.0;     // N
    double       peak_support_reaction_load_cell = 0.0; // N
    unsigned int broken_joints = 0;          // of the beam, at the end (all stages so far)
    unsigned int yielded_bars  = 0;          // bar elements and bar joints yielded (or ruptured), at the end
    double       energy_residual = 0.0;      // largest relative residual during the stage
    double       settling_energy = 0.0;      // J the settling damping removed in the stage
    double       wall_time = 0.0;            // s
  };

  /**
   * Runs the impacts of a scene one after another on the same model
   * (doc/impact_sequences.md). Made before the solver: it places the first
   * drop-weight (its mass, speed and gap) into the initial state. After every step
   * it samples the midspan probe, the impact force and the support reactions; once
   * the weight has rebounded off the plate it lifts it away and holds it (fixed),
   * switches on the stage's settling damping, and ends the stage by its criterion;
   * then it places the next weight. Lifting and placing change the model's energy:
   * that work is the ledger term weight_handling; the damping's is settling.
   *
   * Its state (stage, phase, the open stage's running figures, the finished stages,
   * the damping, the weight's masses) goes into a checkpoint as the NamedState
   * 'impact_sequence', so that a restarted sequence continues bit for bit.
   */
  class ImpactSequence : public checkpoint::Stateful
  {
  public:
    ImpactSequence(const Scene &scene, Model &model, double dt);

    /** The viscous settling's rate, 1/s (0: off), for the solver to apply (SolverParts::mass_damping_rate). */
    const double *
    settling_rate() const
    {
      return settling.rate();
    }

    /** Its history.csv columns: the stage, weight handling and settling work. */
    void
    history_names(std::vector<std::string> &names) const;
    void
    history_values(std::vector<double> &values) const;

    /** Adds the sequence's ledger terms to a ledger of the solver (and the scale). */
    void
    complete_ledger(energy::EnergyLedger &ledger);

    /**
     * After each step: the stage's peaks, the lift of a rebounded weight, the settling's
     * kinetic damping, the end of the stage (every step, whatever the output writes).
     * Returns true when the last stage has ended.
     */
    bool
    after_step(const ExplicitSolver &solver, double wall_time);

    /** A stage ended in the last after_step() (a moment for a VTU snapshot). */
    bool
    stage_ended() const
    {
      return just_ended;
    }

    /** The impact (from 1) whose weight the last after_step() lifted away; 0: none. */
    unsigned int
    weight_lifted_in() const
    {
      return lifted_in;
    }

    /** The impact (from 1) whose settling the last after_step() started after the beam's rebound; 0: none. */
    unsigned int
    settling_started_in() const
    {
      return started_in;
    }

    /**
     * How far above its starting gap the last placed weight had to start, m: fragments of
     * the beam lay where it would have started (0: none).
     */
    double
    last_placement_raise() const
    {
      return placement_raise;
    }

    /** Records the open stage as ending now (the run stopped: end time or failure). */
    void
    close_open_stage(const ExplicitSolver *solver, const std::string &reason, double wall_time);

    const std::vector<StageResult> &
    results() const
    {
      return finished;
    }

    /**
     * The finished stages and the open one as if it ended now with `reason` (a run
     * stopped by a signal: its summary names the stage it stopped in), without ending
     * it: the state, and so the checkpoint's continuation, stays as it is.
     */
    std::vector<StageResult>
    results_at_stop(const ExplicitSolver &solver, const std::string &reason, double wall_time) const;
    unsigned int
    current_stage() const
    {
      return stage;
    }
    /** The last stage has ended: there is nothing left to run. */
    bool
    all_done() const
    {
      return done;
    }

    /** Group of the sequence's state in a checkpoint (under extra/). */
    static constexpr const char *checkpoint_name = "impact_sequence";

    void
    save(checkpoint::CheckpointWriter &file, const std::string &prefix) const override;
    /** Throws CheckpointError if the stored sequence is not this scene's. */
    void
    load(const checkpoint::CheckpointReader &file, const std::string &prefix) override;

    /** One line per ended stage for the log. */
    std::string
    report(const StageResult &r, unsigned int k) const;

    /**
     * The sampling interval of the Toronto tests' load cells (about 2 400 Hz, per the
     * secondary source of shared/data/saatci2009), s: the forces' peaks are also given
     * as the largest mean over this long, as those cells measured them.
     */
    static constexpr double load_cell_interval = 1.0 / 2400.0;

    /**
     * The window over which the midspan probe's velocity is the beam's slow motion, s,
     * whose turn from up to down ends the rebound ('Settling start = rebound'): the
     * Toronto beams' slow modes (7-150 Hz) pass, the ringing of the plate, the supports
     * and loose pieces (kHz) is averaged out; the top is found half a window late.
     */
    static constexpr double slow_motion_window = 1e-3;

  private:
    enum class Phase
    {
      impact,  // the weight falls, strikes, rebounds
      settling // the weight is lifted away; the beam comes to rest
    };

    void
    start_stage(const ExplicitSolver *solver, double wall_time);
    void
    place_weight(unsigned int k, bool initial);
    void
    lift_weight(const ExplicitSolver &solver);
    void
    end_stage(const ExplicitSolver &solver, const std::string &reason, double wall_time);
    /** The open stage with the figures of its end filled in as of now. */
    StageResult
    open_stage_ending_now(const ExplicitSolver &solver, const std::string &reason, double wall_time) const;
    double
    weight_energy_terms(const ExplicitSolver &solver) const; // stored + kinetic - gravity work
    double
    midspan_displacement() const;
    double
    midspan_velocity() const;

    const Scene                &scene;
    Model                      &model;
    double                      dt;
    const ImpactSequenceInput  &input;
    loading::SettlingDamping    settling;
    loading::WindowedVelocity   probe_motion; // the midspan probe over slow_motion_window

    std::vector<unsigned int> weight_nodes, plate_nodes, support_bodies;
    std::vector<double>       weight_base_mass; // per weight node, as built
    double                    base_mass = 0.0;   // kg, the weight as built
    double                    weight_handling = 0.0, energy_scale = 0.0;

    unsigned int stage = 0; // index of the running stage
    unsigned int lifted_in = 0; // see weight_lifted_in()
    unsigned int started_in = 0; // see settling_started_in()
    double       placement_raise = 0.0; // see last_placement_raise()
    Phase        phase = Phase::impact;
    bool         struck = false, just_ended = false, done = false;
    double       rest_since = -1.0;
    double       settling_at_start = 0.0, wall_at_start = 0.0;
    double       last_wall_time = 0.0; // of the last after_step(), for the open stage's wall time
    StageResult  open;
    std::vector<StageResult> finished;

    // the impulses of the last window_steps steps (load_cell_interval / dt), per step: the
    // weight's on the plate, then each support's reaction; oldest at ring_position
    unsigned int        window_steps = 1;
    std::vector<double> impulse_ring;
    unsigned int        ring_position = 0;
    std::vector<double> impulses_now; // scratch of after_step()
    void
    current_impulses(std::vector<double> &impulses) const;
    void
    fill_impulse_ring();
  };
} // namespace rc_fdem::app
