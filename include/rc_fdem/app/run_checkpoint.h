#pragma once
// The checkpoint of a run (doc/checkpoint_restart.md): what Simulation::run writes
// and reads back, and the identity checks that keep a checkpoint to its own scene,
// mesh and format.

#include <rc_fdem/app/model.h>
#include <rc_fdem/app/scene.h>
#include <rc_fdem/checkpoint/checkpoint_file.h>
#include <rc_fdem/energy/energy_ledger.h>
#include <rc_fdem/time/explicit_solver.h>

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace rc_fdem::app
{
  /** What the time loop of Simulation::run carries besides the model and the solver. */
  struct LoopState
  {
    unsigned long history_bytes = 0; // of history.csv up to the checkpoint
    using Records = std::vector<std::pair<double, std::string>>;
    Records       triangle_vtu, joint_vtu, bar_vtu; // the VTU series so far
    double        max_relative_residual = 0.0, final_relative_residual = 0.0;
    double        speed_bound = 0.0; // from the initial state, m/s
    energy::EnergyLedger ledger;     // of the last history row
  };

  /**
   * A part of the run with state that is neither in the Model nor the solver (e.g. a
   * stage sequence and its own passes): saved under `extra/<name>`.
   */
  struct NamedState
  {
    std::string          name;
    checkpoint::Stateful *part;
  };

  /** Bumped whenever the layout or meaning of a dataset changes (2: the concrete joints'
   *  points as one dataset per member, the settling's `kinetic` one value; session 15.
   *  3: `passes/<k>` in the order of the force-pass table, contact, interlock, bars;
   *  the sequence's stages with their load-cell peaks and its impulse window; session 16.
   *  4: the settling without its last forces, which the triangle pass now books in the
   *  step that applies them; session 17.
   *  5: the settling's start (waiting for the rebound), its centre-of-mass peak, and
   *  the window of the midspan probe's motion; session 24.
   *  6: the settling's count of rebounds still to come; session 25). */
  inline constexpr unsigned int checkpoint_format_version = 6;
  inline constexpr const char  *checkpoint_file_name      = "checkpoint.h5";

  /** Hash of the entries that define the model: all but Output/ and Time/End time. */
  std::uint64_t
  scene_hash(const Scene &scene);

  /**
   * The same without the impact sequence's entries ('Impact <k>/', 'Impact sequence/'):
   * equal for two scenes that differ in their impacts only.
   */
  std::uint64_t
  scene_hash_without_impacts(const Scene &scene);

  /** `checkpoint-impact-K.h5`: the state when impact K (from 1) of a sequence ended. */
  std::string
  impact_checkpoint_file_name(unsigned int impact);

  /** Hash of the node, triangle and joint counts and the reference coordinates. */
  std::uint64_t
  mesh_hash(const Model &model);

  /**
   * Writes `<folder>/<file_name>` (checkpoint.h5, or an impact's checkpoint) through
   * `<file_name>.tmp` and a rename, so the previous checkpoint stays whole until the
   * new one is. Returns its size in bytes.
   */
  std::uintmax_t
  write_checkpoint(const std::string &folder, const std::string &file_name, const Scene &scene,
                   const Model &model, const ExplicitSolver &solver, const LoopState &loop,
                   const std::vector<NamedState> &extra = {});

  /** A checkpoint opened for a restart, its header checked against the scene and mesh. */
  class Checkpoint
  {
  public:
    /** Throws InputError naming `file` if it is not a checkpoint of this scene and mesh. */
    Checkpoint(const std::string &file, const Scene &scene, const Model &model);
    ~Checkpoint();

    /** Loads the state into a model and solver built from the same scene. */
    void
    load(Model &model, ExplicitSolver &solver, LoopState &loop,
         const std::vector<NamedState> &extra = {}) const;
    /** Loads the named parts only (to check them before the run writes anything). */
    void
    load_extra(const std::vector<NamedState> &extra) const;

    const std::string &
    file() const
    {
      return path;
    }
    /** The folder that holds the checkpoint and the outputs written before it. */
    std::string
    folder() const;
    /** Moves the checkpoint's folder (the restart turned a killed run's folder into .failed). */
    void
    set_folder(const std::string &new_folder);
    double
    time() const
    {
      return checkpoint_time;
    }
    unsigned long
    steps() const
    {
      return checkpoint_steps;
    }
    const std::string &
    written_by() const
    {
      return program_version;
    }
    /** The output files written before the checkpoint, to be carried on. */
    std::vector<std::string>
    earlier_outputs() const;

  private:
    std::string                                   path;
    std::unique_ptr<checkpoint::CheckpointReader> reader;
    double                                        checkpoint_time  = 0.0;
    unsigned long                                 checkpoint_steps = 0;
    std::string                                   program_version;
    LoopState                                     records; // the output records only
  };
} // namespace rc_fdem::app
