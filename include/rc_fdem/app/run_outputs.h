#pragma once

#include <rc_fdem/app/impact_sequence.h>
#include <rc_fdem/app/model.h>
#include <rc_fdem/app/run_checkpoint.h>
#include <rc_fdem/energy/energy_ledger.h>
#include <rc_fdem/output/bar_vtu_writer.h>
#include <rc_fdem/output/history_writer.h>
#include <rc_fdem/output/joint_vtu_writer.h>
#include <rc_fdem/output/vtu_writer.h>

#include <optional>
#include <string>
#include <vector>

namespace rc_fdem::app
{
  /** Damaged and broken joints of all fracture groups. */
  output::JointCounts
  count_joints(const Model &model);

  /**
   * What a run writes as it goes, into its output folder: the VTU series of the
   * triangles (and, in scenes with them, of the joints and the bars) and history.csv
   * (energies, probes, joint counts, the columns of the force passes and the impact
   * sequence). It reads the model and never changes it. After a restart the series and
   * history.csv go on from the records of the checkpoint.
   */
  class RunOutputs
  {
  public:
    /** `restart`: the loop state of the checkpoint to go on from; none: a new run. */
    RunOutputs(const Scene &scene, const Model &model, const ImpactSequence *sequence,
               const std::string &folder, const LoopState *restart);

    /** Triangles, joints and bars at time t. */
    void
    write_vtu(double time);

    /**
     * A history row of the step that evaluated `ledger`: the displacement probes at
     * x(n), taken by sample_positions() before that step, and the others (reactions,
     * from the forces of that step) now.
     */
    void
    sample_positions();
    void
    write_history(unsigned long step, const energy::EnergyLedger &ledger);

    /** What a checkpoint keeps to go on with the series: history bytes (flushed) and VTU records. */
    void
    records(LoopState &loop);

  private:
    const Model                          &model;
    const ImpactSequence                 *sequence;
    const bool                            with_fracture;
    output::VtuWriter                     triangles;
    std::optional<output::JointVtuWriter> joints;
    std::optional<output::BarVtuWriter>   bars;
    std::optional<output::HistoryWriter>  history;
    std::vector<double>                   probe_values, pass_values;
  };
} // namespace rc_fdem::app
