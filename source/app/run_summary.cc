#include <rc_fdem/app/run_summary.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <tuple>

namespace rc_fdem::app
{
  namespace
  {
    std::string
    fracture_keys(const RunSummary &s)
    {
      char buffer[256];
      std::snprintf(buffer, sizeof buffer,
                    ",\n  \"damaged_joints\": %u,\n  \"broken_joints\": %u,\n"
                    "  \"fracture_dissipation_J\": %.9e",
                    s.n_damaged_joints, s.n_broken_joints, s.fracture_dissipation);
      return buffer;
    }

    const char *
    mode_name(const joints::JointDamageMode mode)
    {
      switch (mode)
        {
          case joints::JointDamageMode::tension:
            return "tension";
          case joints::JointDamageMode::shear:
            return "shear";
          case joints::JointDamageMode::mixed:
            return "mixed";
          default:
            return "intact";
        }
    }

    // A JSON string's contents: quotes, backslashes and control characters escaped.
    std::string
    json_escaped(const std::string &text)
    {
      std::string out;
      for (const char c : text)
        if (c == '"' || c == '\\')
          out += '\\', out += c;
        else if (static_cast<unsigned char>(c) < 0x20)
          {
            char buffer[8];
            std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
            out += buffer;
          }
        else
          out += c;
      return out;
    }

    // summary.json's "stages": the figures of each impact (doc/impact_sequences.md)
    std::string
    stage_keys(const std::vector<StageResult> &stages)
    {
      std::string out = ",\n  \"stages\": [";
      for (unsigned int k = 0; k < stages.size(); ++k)
        {
          const StageResult &r = stages[k];
          char               buffer[2048];
          std::snprintf(buffer, sizeof buffer,
                        "%s\n    {\n"
                        "      \"stage\": %u,\n"
                        "      \"drop_mass_kg\": %.6g,\n"
                        "      \"start_time_s\": %.9e,\n"
                        "      \"end_time_s\": %.9e,\n"
                        "      \"start_step\": %lu,\n"
                        "      \"end_step\": %lu,\n"
                        "      \"end_reason\": \"%s\",\n"
                        "      \"weight_lifted_at_s\": %.9e,\n"
                        "      \"settling_started_at_s\": %.9e,\n"
                        "      \"peak_midspan_displacement_mm\": %.9e,\n"
                        "      \"time_of_peak_ms\": %.9e,\n"
                        "      \"residual_midspan_displacement_mm\": %.9e,\n"
                        "      \"peak_impact_force_kN\": %.9e,\n"
                        "      \"peak_support_reaction_kN\": %.9e,\n"
                        "      \"load_cell_interval_s\": %.9e,\n"
                        "      \"peak_impact_force_load_cell_kN\": %.9e,\n"
                        "      \"peak_support_reaction_load_cell_kN\": %.9e,\n"
                        "      \"broken_joints\": %u,\n"
                        "      \"yielded_bars\": %u,\n"
                        "      \"energy_residual\": %.6e,\n"
                        "      \"settling_energy_J\": %.9e,\n"
                        "      \"wall_time_s\": %.4f\n"
                        "    }",
                        k == 0 ? "" : ",", k + 1, r.drop_mass, r.start_time, r.end_time, r.start_step,
                        r.end_step, r.end_reason.c_str(), r.weight_lifted_at, r.settling_started_at,
                        1e3 * r.peak_midspan_displacement, 1e3 * r.time_of_peak,
                        1e3 * r.residual_midspan_displacement, 1e-3 * r.peak_impact_force,
                        1e-3 * r.peak_support_reaction, ImpactSequence::load_cell_interval,
                        1e-3 * r.peak_impact_force_load_cell, 1e-3 * r.peak_support_reaction_load_cell,
                        r.broken_joints, r.yielded_bars,
                        r.energy_residual, r.settling_energy, r.wall_time);
          out += buffer;
        }
      return out + "\n  ]";
    }

    // What each effect cost: name, wall time, share of the run's wall time, per step.
    std::string
    effect_keys(const RunSummary &s)
    {
      const auto &names = s.effect_costs.names();
      if (names.empty())
        return {};
      std::string out = ",\n  \"effects\": [";
      char        buffer[512];
      for (std::size_t i = 0; i < names.size(); ++i)
        {
          const double seconds = s.effect_costs.seconds()[i];
          std::snprintf(buffer, sizeof buffer,
                        "%s\n    {\"name\": \"%s\", \"wall_time_s\": %.6f, \"share\": %.6f, "
                        "\"us_per_step\": %.4f}",
                        i == 0 ? "" : ",", json_escaped(names[i]).c_str(), seconds,
                        s.wall_time > 0.0 ? seconds / s.wall_time : 0.0,
                        1e6 * seconds / std::max(1.0, double(s.n_steps_run)));
          out += buffer;
        }
      return out + "\n  ]";
    }

    // the last history step's energy balance, J: every term by name, and the residual
    std::string
    energy_keys(const RunSummary &s)
    {
      if (!s.with_ledger)
        return {};
      const energy::EnergyLedger &l = s.ledger;
      char                        buffer[1024];
      std::snprintf(buffer, sizeof buffer,
                    ",\n  \"energy\": {\n    \"time_s\": %.9e,\n    \"initial_J\": %.9e,\n"
                    "    \"external_work_J\": %.9e,\n    \"weight_handling_J\": %.9e,\n"
                    "    \"kinetic_J\": %.9e,\n    \"strain_J\": %.9e,\n    \"bond_J\": %.9e,\n"
                    "    \"viscous_J\": %.9e,\n    \"fracture_J\": %.9e,\n    \"settling_J\": %.9e,\n"
                    "    \"force_passes\": [",
                    l.time, l.initial, l.external_work, l.weight_handling, l.kinetic, l.strain, l.bond,
                    l.viscous, l.fracture, l.settling);
      std::string out = buffer;
      for (std::size_t i = 0; i < s.pass_energies.size(); ++i)
        {
          const auto &p = s.pass_energies[i];
          std::snprintf(buffer, sizeof buffer,
                        "%s\n      {\"name\": \"%s\", \"stored_J\": %.9e, \"dissipated_J\": %.9e}",
                        i == 0 ? "" : ",", json_escaped(p.effect).c_str(), p.stored, p.dissipated);
          out += buffer;
        }
      std::snprintf(buffer, sizeof buffer,
                    "%s],\n    \"residual_J\": %.9e,\n    \"scale_J\": %.9e,\n"
                    "    \"relative_residual\": %.6e\n  }",
                    s.pass_energies.empty() ? "" : "\n    ", l.residual(), l.scale, l.relative_residual());
      return out + buffer;
    }
  } // namespace

  void
  write_summary(const std::string &file, const Scene &scene, const RunSummary &s,
                const bool with_fracture, const std::string &reason)
  {
    std::ofstream out(file);
    out << "{\n  \"status\": \""
        << (s.interrupted ? "interrupted" : reason.empty() ? "finished" : "failed") << "\",\n";
    if (!reason.empty())
      out << "  \"reason\": \"" << json_escaped(reason) << "\",\n";
    const double  rate = s.wall_time > 0.0 ? s.n_triangles * double(s.n_steps_run) / s.wall_time : 0.0;
    char          buffer[2048];
    std::snprintf(buffer, sizeof buffer,
                  "  \"scene\": \"%s\",\n"
                  "  \"triangles\": %u,\n"
                  "  \"joints\": %u,\n"
                  "  \"steps\": %lu,\n"
                  "  \"steps_run\": %lu,\n"
                  "  \"end_time_s\": %.9e,\n"
                  "  \"dt_s\": %.9e,\n"
                  "  \"dt_critical_s\": %.9e,\n"
                  "  \"dt_over_dt_critical\": %.6f,\n"
                  "  \"dt_critical_row_sum_s\": %.9e,\n"
                  "  \"threads\": %u,\n"
                  "  \"wall_time_s\": %.4f,\n"
                  "  \"triangle_steps_per_second\": %.4e,\n"
                  "  \"max_energy_residual\": %.6e,\n"
                  "  \"final_energy_residual\": %.6e%s",
                  json_escaped(scene.name).c_str(), s.n_triangles, s.n_joints, s.n_steps, s.n_steps_run, s.end_time, s.dt,
                  s.dt_critical, s.dt / s.dt_critical, s.dt_row_sum, s.n_threads, s.wall_time, rate,
                  s.max_relative_residual, s.final_relative_residual,
                  with_fracture ? fracture_keys(s).c_str() : "");
    out << buffer << (s.stages.empty() ? "" : stage_keys(s.stages)) << energy_keys(s) << effect_keys(s)
        << "\n}\n";
  }

  void
  write_breaks(const std::string &file, const Model &m)
  {
    struct Row
    {
      const joints::BrokenJoint *joint;
      unsigned int               group, order;
    };
    std::vector<Row> rows;
    for (unsigned int g = 0; g < m.fracture_groups.size(); ++g)
      for (unsigned int i = 0; i < m.fracture_groups[g].broken.size(); ++i)
        rows.push_back({&m.fracture_groups[g].broken[i], g, i});
    std::stable_sort(rows.begin(), rows.end(), [](const Row &a, const Row &b) {
      return std::tie(a.joint->step, a.group, a.order) < std::tie(b.joint->step, b.group, b.order);
    });
    std::ofstream out(file);
    out << "time_s,step,x_m,y_m,mode,material,joint\n";
    char buffer[256];
    for (const auto &r : rows)
      {
        std::snprintf(buffer, sizeof buffer, "%.9e,%lu,%.9e,%.9e,%s,%s,%u\n", r.joint->time,
                      r.joint->step, r.joint->x, r.joint->y, mode_name(r.joint->mode),
                      m.fracture_groups[r.group].material_name.c_str(), r.joint->mesh_joint);
        out << buffer;
      }
  }

} // namespace rc_fdem::app
