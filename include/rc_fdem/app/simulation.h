#pragma once

#include <rc_fdem/app/impact_sequence.h>
#include <rc_fdem/app/model.h>
#include <rc_fdem/app/run_checkpoint.h>
#include <rc_fdem/app/run_summary.h>
#include <rc_fdem/app/scene.h>
#include <rc_fdem/output/output_directory.h>
#include <rc_fdem/time/effect_costs.h>

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace rc_fdem::app
{
  /**
   * One run of a scene: checks the output folder and builds the model (every input
   * check happens here, before any file is written), then integrates to the end
   * time, writing the VTU series, history.csv, summary.json, log.txt and a copy of
   * the scene into the output folder (output::OutputDirectory: a failed run leaves
   * earlier results alone and writes into '<dir>.failed').
   */
  class Simulation
  {
  public:
    Simulation(const Scene &scene, unsigned int n_threads);

    /** dt of the run, after the checks against dt_critical. */
    double
    time_step() const
    {
      return dt;
    }
    const Model &
    model() const
    {
      return the_model;
    }

    /** Seconds of wall time between progress lines (default 5; <= 0: every few steps). */
    void
    set_progress_interval(const double seconds)
    {
      progress_interval = seconds;
    }

    /**
     * Continue from a checkpoint instead of the scene's initial state (--restart).
     * Checks the checkpoint against the scene and mesh and that the outputs written
     * before it are still beside it; throws InputError, writing nothing.
     */
    void
    restart_from(const std::string &checkpoint_file);

    /** Test hook (--stop-after-steps): raise the stop flag on the first history step from step n. */
    void
    set_stop_after_steps(const unsigned long n)
    {
      stop_after_steps = n;
    }

    /**
     * Runs to the end time; throws RunError (with the folder holding the failed run's
     * files), leaving earlier output intact, or InputError if another run holds the
     * output folder's lock.
     */
    RunSummary
    run();

  private:
    // What one call of run() works with (simulation.cc); run() is the steps below.
    struct ActiveRun;
    void
    open_log(ActiveRun &run);
    void
    carry_earlier_outputs(ActiveRun &run);
    void
    make_solver(ActiveRun &run);
    void
    plan_steps(ActiveRun &run) const;
    void
    open_outputs(ActiveRun &run);
    void
    integrate(ActiveRun &run);
    RunSummary
    stop_interrupted(ActiveRun &run);
    RunSummary
    finish(ActiveRun &run);
    [[noreturn]] void
    fail(ActiveRun &run, const std::exception &e);
    // parts of the steps above
    void
    save_checkpoint(ActiveRun &run, const std::string &file_name);
    void
    record_costs(ActiveRun &run, EffectCosts::Clock::time_point end) const;
    void
    record_fracture(ActiveRun &run) const;
    /** The last history step's energy balance into the summary. */
    void
    record_energy(ActiveRun &run) const;

    const Scene            &scene;
    unsigned int            n_threads;
    output::OutputDirectory folder; // checked before the model is built
    Model                   the_model;
    double                  dt;
    double                  progress_interval = 5.0;
    // scenes with 'Impact <k>' subsections: made with the model, as its first drop-weight
    // is part of the initial state (and of the mesh a checkpoint is checked against)
    std::optional<ImpactSequence> sequence;
    std::unique_ptr<Checkpoint> restart;              // none: start from the scene
    bool                        restart_in_staging = false; // checkpoint of a killed run
    unsigned long               stop_after_steps   = 0;     // 0: no test stop
  };
} // namespace rc_fdem::app
