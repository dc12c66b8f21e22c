#pragma once

#include <rc_fdem/app/impact_sequence.h>
#include <rc_fdem/app/model.h>
#include <rc_fdem/app/run_checkpoint.h>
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
  /** A run that started but could not finish (energy residual past its bound, NaN). */
  class RunError : public std::runtime_error
  {
  public:
    explicit RunError(const std::string &what, std::string output_folder = "")
      : std::runtime_error(what)
      , output_folder(std::move(output_folder))
    {}

    /** Where the failed run's files are ('<dir>.failed'); empty: not known yet. */
    std::string output_folder;
  };

  /** Figures of a finished run, as written to summary.json. */
  struct RunSummary
  {
    unsigned int  n_triangles = 0, n_joints = 0, n_threads = 1;
    unsigned long n_steps = 0;       // the run's steps, from t = 0
    unsigned long n_steps_run = 0;   // of which this process did (fewer after a restart)
    double        dt = 0.0, dt_critical = 0.0, end_time = 0.0;
    double        dt_row_sum = 0.0; // the per-node bound dt_critical improves on
    double        wall_time = 0.0, max_relative_residual = 0.0, final_relative_residual = 0.0;
    // scenes with fracture only (written to summary.json only then)
    unsigned int  n_damaged_joints = 0, n_broken_joints = 0;
    double        fracture_dissipation = 0.0;
    // scenes with impacts only: one per impact (written to summary.json only then)
    std::vector<StageResult> stages;
    // a graceful stop (SIGINT, SIGTERM): the run wrote its checkpoint and stopped early
    bool          interrupted = false;
    std::string   output_folder, checkpoint_file; // where the run's files and checkpoint are
    // wall time per effect over wall_time: set-up, the solver's effects, the loop's output
    EffectCosts   effect_costs;
  };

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
