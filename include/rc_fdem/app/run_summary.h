#pragma once

#include <rc_fdem/app/impact_sequence.h>
#include <rc_fdem/app/model.h>
#include <rc_fdem/app/scene.h>
#include <rc_fdem/time/effect_costs.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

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
    // the energy balance of the last history step, each force pass's terms by name
    // (written to summary.json once a history step was made)
    bool                            with_ledger = false;
    energy::EnergyLedger            ledger;
    std::vector<energy::PassEnergy> pass_energies;
  };

  /**
   * summary.json: the run's figures, per impact and per effect. `reason` empty: the
   * run finished (or was interrupted); otherwise why it failed.
   */
  void
  write_summary(const std::string &file, const Scene &scene, const RunSummary &summary,
                bool with_fracture, const std::string &reason = "");

  /**
   * breaks.csv: every broken joint, in the order of breaking (groups merged by step,
   * then group, then the order within the group: deterministic).
   */
  void
  write_breaks(const std::string &file, const Model &model);
} // namespace rc_fdem::app
