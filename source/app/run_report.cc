#include <rc_fdem/app/effects_report.h>
#include <rc_fdem/app/run_report.h>
#include <rc_fdem/app/version.h>
#include <rc_fdem/output/run_log.h>

#include <cmath>
#include <sstream>

namespace rc_fdem::app
{
  using output::seconds_text;

  namespace
  {
    // each force pass's terms of the ledger, by name: "contact (...): stored X J, dissipated Y J, "
    std::string
    pass_terms(const Model &model)
    {
      std::ostringstream out;
      for (const auto &p : model.force_passes)
        out << p->effect_name() << ": stored " << p->stored_energy() << " J, dissipated "
            << p->dissipated_energy() << " J, ";
      return out.str();
    }
  } // namespace

  std::string
  run_header(const Scene &scene, const Model &model, const unsigned int n_threads, const double dt,
             const unsigned long n_steps, const std::string &final_folder,
             const std::string &staging_folder)
  {
    const unsigned int limiting      = model.critical.limiting_node;
    const std::string &limiting_body = scene.bodies[model.mesh.triangle_body[limiting % model.mesh.n_triangles]].name;
    std::ostringstream head;
    head << app::version_string() << ": scene '" << scene.name << "' (" << scene.file
         << "): " << model.mesh.n_triangles << " triangles, " << model.mesh.joints.size()
         << " joints, " << model.mesh.n_nodes() << " nodes, " << n_threads
         << " thread(s)\n"
         << effects_report(scene, model) << "  dt = " << seconds_text(dt)
         << ", dt_critical = " << seconds_text(model.critical.dt_critical)
         << ", dt / dt_critical = " << dt / model.critical.dt_critical << " (limited by "
         << (model.critical.limit == CriticalTimeStep::Limit::force_passes ? "the contact penalty" :
             model.critical.limit == CriticalTimeStep::Limit::bar          ? "the bars" :
             model.critical.limit == CriticalTimeStep::Limit::joint        ? "a joint's penalty" :
                                                                         "a triangle")
         << " at a node of body '" << limiting_body << "' at (" << model.mesh.reference_x[limiting]
         << ", " << model.mesh.reference_y[limiting] << ") m"
         << (model.critical.damping_factor < 0.995 ?
               "; viscous damping shortens its bound to " +
                 std::to_string(int(std::round(100.0 * model.critical.damping_factor))) +
                 " % of its undamped value" :
               std::string())
         << "; the per-node row-sum bound is " << seconds_text(model.critical.dt_row_sum)
         << (model.critical.mass_splits > 0 ?
               ", improved on by " + std::to_string(model.critical.mass_splits) +
                 " round(s) of the mass split" :
               std::string())
         << ")\n"
         << (dt > model.critical.dt_critical ?
               "  warning: dt exceeds dt_critical ('Time/Safety factor' above 1): stability is "
               "not guaranteed; the energy residual bound stops a run that goes unstable\n" :
               "")
         << "  " << n_steps << " steps to t = " << seconds_text(n_steps * dt)
         << "; output in " << final_folder << " (now " << staging_folder << ")";
    return head.str();
  }

  std::string
  run_tail(const energy::EnergyLedger &ledger, const RunSummary &summary, const unsigned long first_step,
           const Model &model, const bool with_sequence, const std::string &final_folder)
  {
    std::ostringstream tail;
    tail << "  energy: kinetic " << ledger.kinetic << " J, strain " << ledger.strain
         << " J, bond " << ledger.bond << " J, viscous " << ledger.viscous
         << " J, fracture " << ledger.fracture << " J, " << pass_terms(model)
         << "external work " << ledger.external_work
         << (with_sequence ? " J, weight handling " + std::to_string(ledger.weight_handling) +
                          " J, settling " + std::to_string(ledger.settling) :
                        std::string())
         << " J, residual "
         << ledger.residual() << " J (" << ledger.relative_residual() << " of "
         << ledger.scale << " J)\n"
         << "  " << summary.n_steps_run << " steps in " << summary.wall_time << " s"
         << (first_step > 0 ? " (since the restart at step " + std::to_string(first_step) + ")" :
                              std::string())
         << ": " << summary.n_triangles * double(summary.n_steps_run) / summary.wall_time
         << " triangle-steps/s; what each effect cost:\n"
         << summary.effect_costs.table(summary.wall_time, summary.n_steps_run);
    for (const auto &p : model.force_passes)
      if (const std::string line = p->report(); !line.empty())
        tail << "\n  " << line;
    tail << "\n  output in " << final_folder;
    return tail.str();
  }

  output::CrackPictureRequest
  crack_picture_request(const Scene &scene, const std::string &run_folder,
                        const std::string &final_folder)
  {
    output::CrackPictureRequest request{run_folder, final_folder, scene.impacts.midspan_probe, ""};
    if (request.deflection_probe.empty())
      for (const auto &p : scene.probes)
        if (p.quantity == output::Probe::Quantity::displacement && p.component == 1)
          {
            request.deflection_probe = p.name;
            break;
          }
    for (const auto &b : scene.bodies)
      if (b.role == BodyRole::drop_weight)
        {
          request.drop_weight = b.name;
          break;
        }
    return request;
  }

} // namespace rc_fdem::app
