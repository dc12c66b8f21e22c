#pragma once

#include <rc_fdem/app/model.h>
#include <rc_fdem/app/run_summary.h>
#include <rc_fdem/app/scene.h>
#include <rc_fdem/energy/energy_ledger.h>
#include <rc_fdem/output/crack_pictures.h>

#include <string>

namespace rc_fdem::app
{
  /**
   * What a run prints first: the scene and its sizes, the effects it switched on, dt
   * against dt_critical with what limits it and where (the mesh to coarsen or improve
   * for a larger step), the number of steps and the output folder.
   */
  std::string
  run_header(const Scene &scene, const Model &model, unsigned int n_threads, double dt,
             unsigned long n_steps, const std::string &final_folder, const std::string &staging_folder);

  /**
   * What a finished run prints last: the energy ledger with its residual, the steps
   * and their speed, what each effect cost, the force passes' reports.
   */
  std::string
  run_tail(const energy::EnergyLedger &ledger, const RunSummary &summary, unsigned long first_step,
           const Model &model, bool with_sequence, const std::string &final_folder);

  /**
   * What the crack pictures plot: the midspan probe (of the impact sequence, else the
   * first y-displacement probe) and the drop-weight; empty names: the script guesses.
   */
  output::CrackPictureRequest
  crack_picture_request(const Scene &scene, const std::string &run_folder,
                        const std::string &final_folder);
} // namespace rc_fdem::app
