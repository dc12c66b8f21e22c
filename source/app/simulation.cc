#include <rc_fdem/app/effects_report.h>
#include <rc_fdem/app/simulation.h>
#include <rc_fdem/app/version.h>
#include <rc_fdem/base/input_error.h>
#include <rc_fdem/checkpoint/stop_request.h>
#include <rc_fdem/output/bar_vtu_writer.h>
#include <rc_fdem/output/crack_pictures.h>
#include <rc_fdem/output/history_writer.h>
#include <rc_fdem/output/joint_vtu_writer.h>
#include <rc_fdem/output/output_directory.h>
#include <rc_fdem/output/run_log.h>
#include <rc_fdem/output/vtu_writer.h>
#include <rc_fdem/time/explicit_solver.h>

#include <algorithm>
#include <chrono>
#include <optional>
#include <tuple>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace rc_fdem::app
{
  namespace
  {
    // More steps than any run can make in reasonable time (1e9 steps of a 10 000-triangle
    // scene are about a week on one core).
    constexpr double max_steps = 1e9;
    // More VTU outputs than anyone opens in ParaView (each set is a file per triangle,
    // joint and bar series: a VTU every step of a long run fills the disk).
    constexpr double max_vtu_outputs = 1e5;

    std::string
    seconds(const double value)
    {
      char buffer[32];
      std::snprintf(buffer, sizeof buffer, "%.4g s", value);
      return buffer;
    }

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

    // breaks.csv: every broken joint, in the order of breaking (groups merged by time,
    // then step, then group, then the order within the group: deterministic).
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

    // What the crack pictures plot: the midspan probe (of the impact sequence, else the
    // first y-displacement probe) and the drop-weight; empty names: the script guesses.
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
                        "      \"peak_midspan_displacement_mm\": %.9e,\n"
                        "      \"time_of_peak_ms\": %.9e,\n"
                        "      \"residual_midspan_displacement_mm\": %.9e,\n"
                        "      \"peak_impact_force_kN\": %.9e,\n"
                        "      \"peak_support_reaction_kN\": %.9e,\n"
                        "      \"broken_joints\": %u,\n"
                        "      \"yielded_bars\": %u,\n"
                        "      \"energy_residual\": %.6e,\n"
                        "      \"settling_energy_J\": %.9e,\n"
                        "      \"wall_time_s\": %.4f\n"
                        "    }",
                        k == 0 ? "" : ",", k + 1, r.drop_mass, r.start_time, r.end_time, r.start_step,
                        r.end_step, r.end_reason.c_str(), r.weight_lifted_at,
                        1e3 * r.peak_midspan_displacement, 1e3 * r.time_of_peak,
                        1e3 * r.residual_midspan_displacement, 1e-3 * r.peak_impact_force,
                        1e-3 * r.peak_support_reaction, r.broken_joints, r.yielded_bars,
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

    // `reason` empty: the run finished; otherwise why it failed.
    void
    write_summary(const std::string &file, const Scene &scene, const RunSummary &s,
                  const bool with_fracture, const std::string &reason = "")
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
      out << buffer << (s.stages.empty() ? "" : stage_keys(s.stages)) << effect_keys(s) << "\n}\n";
    }
  } // namespace

  Simulation::Simulation(const Scene &scene, const unsigned int n_threads)
    : scene(scene)
    , n_threads(n_threads)
    , folder(scene.output.directory, scene.file)
    , the_model(build_model(scene, n_threads))
  {
    const double dt_critical = the_model.critical.dt_critical;
    if (scene.time.time_step > 0.0)
      {
        dt = scene.time.time_step;
        if (dt > dt_critical)
          throw InputError(scene.file, "Time/Time step",
                           "dt = " + seconds(dt) + " exceeds the critical time step dt_critical = " +
                             seconds(dt_critical) + " of this mesh and these materials");
      }
    else
      dt = scene.time.safety_factor * dt_critical;
    // what makes dt absurd (a value past the plausible, a mesh of a zero-area body)
    // shows here, before the run
    if (!(std::isfinite(dt) && dt > 0.0))
      throw InputError(scene.file, "Time/Time step",
                       "the time step is " + seconds(dt) + " (dt_critical = " + seconds(dt_critical) +
                         "): a material constant, bar or contact entry has an impossible value");
    if (const double n_steps = scene.time.end_time / dt; n_steps > max_steps)
      {
        std::ostringstream problem;
        problem << "t = " << seconds(scene.time.end_time) << " at dt = " << seconds(dt) << " takes "
                << n_steps << " steps, more than " << max_steps
                << " (check the material constants, which set dt_critical)";
        throw InputError(scene.file, "Time/End time", problem.str());
      }
    // as the run counts them: every round(interval / dt) steps, at least every step
    if (scene.output.vtu_interval > 0.0)
      if (const double n_vtu = scene.time.end_time / (std::max(1.0, std::round(scene.output.vtu_interval / dt)) * dt);
          n_vtu > max_vtu_outputs)
        {
          std::ostringstream problem;
          problem << "a VTU output every " << seconds(scene.output.vtu_interval) << " (at dt = "
                  << seconds(dt) << ") to t = " << seconds(scene.time.end_time) << " writes "
                  << n_vtu << " sets of files, more than " << max_vtu_outputs
                  << " (a unit slip? 1e-3 s is one every millisecond)";
          throw InputError(scene.file, "Output/VTU interval", problem.str());
        }
    if (!scene.impacts.stages.empty())
      sequence.emplace(scene, the_model, dt);
  }

  void
  Simulation::restart_from(const std::string &checkpoint_file)
  {
    namespace fs = std::filesystem;
    restart = std::make_unique<Checkpoint>(checkpoint_file, scene, the_model);
    if (sequence)
      {
        // the sequence's state now, so that a checkpoint it cannot continue writes nothing
        restart->load_extra({{ImpactSequence::checkpoint_name, &*sequence}});
        if (sequence->all_done())
          throw InputError(checkpoint_file, "",
                           "the impact sequence had ended at this checkpoint (all " +
                             std::to_string(scene.impacts.stages.size()) +
                             " impacts): nothing is left to continue");
      }
    const std::string source = restart->folder();
    for (const auto &name : restart->earlier_outputs())
      if (!fs::is_regular_file(source + "/" + name))
        throw InputError(checkpoint_file, "",
                         "the output '" + name + "' written before the checkpoint is not beside it in '" +
                           source + "' (a restart carries the earlier outputs on)");
    if (restart->steps() >= static_cast<unsigned long>(std::ceil(scene.time.end_time / dt - 1e-9)))
      throw InputError(checkpoint_file, "",
                       "the checkpoint is at t = " + seconds(restart->time()) +
                         ", not before 'Time/End time' = " + seconds(scene.time.end_time) + " of " + scene.file);
    std::error_code error;
    restart_in_staging = fs::equivalent(source, folder.path(), error);
  }

  RunSummary
  Simulation::run()
  {
    Model &m = the_model;
    // the lock; an InputError here leaves everything as it was
    if (folder.create(restart_in_staging))
      restart->set_folder(folder.failed_path()); // the killed run's folder became .failed
    output::RunLog log(std::cout);
    // a restart goes on with the earlier run's log
    const bool earlier_log = restart && std::filesystem::is_regular_file(restart->folder() + "/log.txt");
    if (earlier_log)
      std::filesystem::copy_file(restart->folder() + "/log.txt", folder.path() + "/log.txt");
    log.attach_file(folder.path() + "/log.txt", earlier_log);

    const bool    with_fracture = !m.fracture_groups.empty();
    RunSummary    summary;
    summary.n_triangles = m.mesh.n_triangles;
    summary.n_joints    = m.mesh.joints.size(); // elastic and concrete
    summary.dt          = dt;
    summary.dt_critical = m.critical.dt_critical;
    summary.dt_row_sum  = m.critical.dt_row_sum;
    energy::EnergyLedger ledger;
    auto joint_counts = [&]() {
      output::JointCounts c;
      for (const auto &g : m.fracture_groups)
        c.damaged += g.n_damaged(), c.broken += g.broken.size();
      return c;
    };
    // the fracture figures of summary.json, and breaks.csv (a finished or interrupted run)
    auto record_fracture = [&]() {
      if (!with_fracture)
        return;
      const auto c = joint_counts();
      summary.n_damaged_joints = c.damaged, summary.n_broken_joints = c.broken;
      summary.fracture_dissipation = ledger.fracture;
      write_breaks(folder.path() + "/breaks.csv", m);
    };
    const auto start = std::chrono::steady_clock::now();
    auto wall_seconds = [&]() {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    try
      {
        std::filesystem::copy_file(scene.file, folder.path() + "/scene.prm",
                                   std::filesystem::copy_options::overwrite_existing);
        if (restart) // the outputs up to the checkpoint go on in this run's folder
          {
            for (const auto &name : restart->earlier_outputs())
              std::filesystem::copy_file(restart->folder() + "/" + name, folder.path() + "/" + name,
                                         std::filesystem::copy_options::overwrite_existing);
            // and the checkpoints of the impacts ended before it, where they are beside it
            // (the earlier run's folder is replaced once this run finishes)
            for (unsigned int k = 1; sequence && k <= sequence->results().size(); ++k)
              if (const std::string name = impact_checkpoint_file_name(k);
                  std::filesystem::is_regular_file(restart->folder() + "/" + name))
                std::filesystem::copy_file(restart->folder() + "/" + name, folder.path() + "/" + name,
                                           std::filesystem::copy_options::overwrite_existing);
          }

        std::vector<ForcePass *> passes;
        for (auto &p : m.force_passes)
          passes.push_back(p.get());
        if (sequence)
          passes.push_back(sequence->settling_pass());
        std::vector<NamedState> extra_state;
        if (sequence)
          extra_state.push_back({ImpactSequence::checkpoint_name, &*sequence});
        ExplicitSolver solver({m.triangles, m.joints, m.bond_law, m.slots, m.state, m.constraints,
                               m.mesh.reference_x, m.mesh.reference_y, m.damping, m.gravity,
                               m.gravity_x, m.gravity_y, &m.fracture_groups, passes, &m.loads},
                              dt, n_threads);
        summary.n_threads = solver.n_threads();
        LoopState loop;
        if (restart)
          {
            restart->load(m, solver, loop, extra_state);
            summary.max_relative_residual   = loop.max_relative_residual;
            summary.final_relative_residual = loop.final_relative_residual;
            ledger                          = loop.ledger;
          }

        const unsigned long n_steps =
          static_cast<unsigned long>(std::ceil(scene.time.end_time / dt - 1e-9));
        const unsigned long history_every =
          scene.output.history_interval > 0.0 ?
            std::max(1UL, static_cast<unsigned long>(std::llround(scene.output.history_interval / dt))) :
            100UL;
        const unsigned long vtu_every =
          scene.output.vtu_interval > 0.0 ?
            std::max(1UL, static_cast<unsigned long>(std::llround(scene.output.vtu_interval / dt))) :
            n_steps;

        {
          // where dt_critical is reached: the mesh to coarsen or improve for a larger step
          const unsigned int limiting      = m.critical.limiting_node;
          const std::string &limiting_body =
            scene.bodies[m.mesh.triangle_body[limiting % m.mesh.n_triangles]].name;
          std::ostringstream head;
          head << app::version_string() << ": scene '" << scene.name << "' (" << scene.file
               << "): " << m.mesh.n_triangles << " triangles, " << m.mesh.joints.size()
               << " joints, " << m.mesh.n_nodes() << " nodes, " << solver.n_threads()
               << " thread(s)\n"
               << effects_report(scene, m) << "  dt = " << seconds(dt)
               << ", dt_critical = " << seconds(m.critical.dt_critical)
               << ", dt / dt_critical = " << dt / m.critical.dt_critical << " (limited by "
               << (m.critical.limit == CriticalTimeStep::Limit::force_passes ? "the contact penalty" :
                   m.critical.limit == CriticalTimeStep::Limit::bar          ? "the bars" :
                   m.critical.limit == CriticalTimeStep::Limit::joint        ? "a joint's penalty" :
                                                                               "a triangle")
               << " at a node of body '" << limiting_body << "' at (" << m.mesh.reference_x[limiting]
               << ", " << m.mesh.reference_y[limiting] << ") m"
               << (m.critical.damping_factor < 0.995 ?
                     "; viscous damping shortens its bound to " +
                       std::to_string(int(std::round(100.0 * m.critical.damping_factor))) +
                       " % of its undamped value" :
                     std::string())
               << "; the per-node row-sum bound is " << seconds(m.critical.dt_row_sum)
               << (m.critical.mass_splits > 0 ?
                     ", improved on by " + std::to_string(m.critical.mass_splits) +
                       " round(s) of the mass split" :
                     std::string())
               << ")\n"
               << (dt > m.critical.dt_critical ?
                     "  warning: dt exceeds dt_critical ('Time/Safety factor' above 1): stability is "
                     "not guaranteed; the energy residual bound stops a run that goes unstable\n" :
                     "")
               << "  " << n_steps << " steps to t = " << seconds(n_steps * dt)
               << "; output in " << folder.final_path() << " (now " << folder.path() << ")";
          log.print(head.str());
          if (restart)
            log.print("  restarted from " + restart->file() + " (written by " + restart->written_by() +
                      ") at t = " + seconds(restart->time()) + ", step " +
                      std::to_string(restart->steps()));
        }

        std::vector<unsigned int> material_of_body;
        for (const auto &b : scene.bodies)
          material_of_body.push_back(b.material);
        output::VtuWriter vtu(m.soup, m.mesh, material_of_body, folder.path());
        std::vector<std::string> probe_names;
        for (const auto &p : m.probes)
          probe_names.push_back(p.name);
        std::vector<std::string> pass_columns;
        for (const auto &p : m.force_passes)
          p->history_names(pass_columns);
        if (sequence)
          sequence->history_names(pass_columns);
        std::vector<double> pass_values;
        auto collect_pass_values = [&]() {
          pass_values.clear();
          for (const auto &p : m.force_passes)
            p->history_values(pass_values);
          if (sequence)
            sequence->history_values(pass_values);
          return pass_values;
        };
        std::optional<output::HistoryWriter> history;
        if (restart)
          history.emplace(folder.path() + "/history.csv", loop.history_bytes, with_fracture);
        else
          history.emplace(folder.path() + "/history.csv", probe_names, with_fracture, pass_columns);
        std::optional<output::JointVtuWriter> joint_vtu;
        if (with_fracture)
          joint_vtu.emplace(folder.path());
        std::optional<output::BarVtuWriter> bar_vtu;
        if (m.rebar)
          bar_vtu.emplace(folder.path());
        auto write_vtu = [&](const double t) {
          std::vector<const joints::JointSet *> sets{&m.joints};
          for (const auto &g : m.fracture_groups)
            sets.push_back(&g.joints);
          std::vector<std::pair<std::string, std::vector<double>>> pass_fields;
          for (const auto &p : m.force_passes)
            p->cell_fields(pass_fields);
          vtu.write(t, m.triangles, sets, m.state, pass_fields);
          if (joint_vtu)
            joint_vtu->write(t, m.fracture_groups, m.state);
          if (bar_vtu)
            bar_vtu->write(t, *m.rebar, m.state);
        };

        if (restart)
          {
            vtu.restore_records(loop.triangle_vtu);
            if (joint_vtu)
              joint_vtu->restore_records(loop.joint_vtu);
            if (bar_vtu)
              bar_vtu->restore_records(loop.bar_vtu);
          }
        else
          write_vtu(0.0);
        auto save_checkpoint = [&](const double speed_bound, const std::string &file_name) {
          const auto began = std::chrono::steady_clock::now();
          LoopState  now{history->bytes_written(), vtu.records(),
                        joint_vtu ? joint_vtu->records() : LoopState::Records{},
                        bar_vtu ? bar_vtu->records() : LoopState::Records{},
                        summary.max_relative_residual, summary.final_relative_residual, speed_bound,
                        ledger};
          const auto bytes = write_checkpoint(folder.path(), file_name, scene, m, solver, now, extra_state);
          char       line[512];
          std::snprintf(line, sizeof line, "  checkpoint at t = %.4g s, step %lu: %s, %.3g MB in %.3g s",
                        solver.time(), solver.n_steps(), file_name.c_str(), bytes / 1e6,
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count());
          log.print(line);
        };
        // No node of a sound run moves faster than the impact and the waves it sends.
        double speed_bound = loop.speed_bound;
        if (!restart)
        {
          double fastest_wave = 0.0;
          for (const auto &mat : scene.materials)
            fastest_wave = std::max(fastest_wave, std::sqrt(mat.young_modulus / mat.density));
          const double initial_speed = find_state_extremes(m.triangles, m.state).largest_speed;
          speed_bound = 10.0 * (initial_speed + fastest_wave);
        }
        const unsigned long checkpoint_every =
          scene.output.checkpoint_interval > 0.0 ?
            std::max(1UL, static_cast<unsigned long>(std::llround(scene.output.checkpoint_interval / dt))) :
            0UL;
        std::vector<double>   probe_values(m.probes.size());
        const unsigned long   first_step = solver.n_steps(); // > 0 after a restart
        output::ProgressMeter progress(n_steps, dt, progress_interval, first_step);
        // What each effect cost: set-up to here, the solver's own split of its steps,
        // and the rest of the loop (output, checks, the impact sequence).
        using Clock           = EffectCosts::Clock;
        const auto loop_start = Clock::now();
        double     solver_seconds = 0.0;
        auto       record_costs   = [&](const Clock::time_point end) {
          const auto between = [](const Clock::time_point a, const Clock::time_point b) {
            return std::chrono::duration<double>(b - a).count();
          };
          EffectCosts costs;
          costs.charge(costs.add("set-up (solver, first output)"), between(start, loop_start));
          costs.append(solver.effect_costs());
          costs.charge(costs.add("output, checks, run control"),
                       between(loop_start, end) - solver_seconds);
          summary.effect_costs = costs;
        };
        try
        {
        std::string impact_checkpoint; // to write at the end of this step: an impact ended
        for (unsigned long s = solver.n_steps(); s < n_steps; ++s)
          {
            const bool history_step = s % history_every == 0 || s + 1 == n_steps;
            if (history_step)
              {
                for (unsigned int p = 0; p < m.probes.size(); ++p)
                  if (m.probes[p].quantity == output::Probe::Quantity::displacement)
                    probe_values[p] = m.probes[p].value(m.mesh, m.state, m.constraints);
                const auto step_began = Clock::now();
                ledger = solver.step_with_energy();
                solver_seconds += std::chrono::duration<double>(Clock::now() - step_began).count();
                if (sequence)
                  sequence->complete_ledger(ledger);
                for (unsigned int p = 0; p < m.probes.size(); ++p)
                  if (m.probes[p].quantity != output::Probe::Quantity::displacement)
                    probe_values[p] = m.probes[p].value(m.mesh, m.state, m.constraints);
                history->write(s, ledger, probe_values,
                              with_fracture ? joint_counts() : output::JointCounts{},
                              collect_pass_values());
                summary.max_relative_residual =
                  std::max(summary.max_relative_residual, ledger.relative_residual());
                summary.final_relative_residual = ledger.relative_residual();
                if (!std::isfinite(ledger.residual()))
                  throw RunError("the solution is no longer finite at t = " + seconds(ledger.time) +
                                 solver.failure_site());
                if (ledger.relative_residual() > scene.time.energy_residual_bound)
                  {
                    std::ostringstream msg;
                    msg << "the energy residual " << ledger.relative_residual()
                        << " of the largest energy exceeds 'Time/Energy residual bound' = "
                        << scene.time.energy_residual_bound << " at t = " << seconds(ledger.time)
                        << solver.failure_site();
                    throw RunError(msg.str());
                  }
                // Checked on history steps only (read-only: the state does not depend on it).
                const StateExtremes extremes = solver.state_extremes();
                if (extremes.n_inverted > 0 || !(extremes.largest_speed <= speed_bound))
                  {
                    std::ostringstream msg;
                    msg << "at t = " << seconds(ledger.time) << " "
                        << (extremes.n_inverted > 0 ?
                              std::to_string(extremes.n_inverted) + " triangle(s) inverted" :
                              "a node moves faster than the physical bound " +
                                std::to_string(speed_bound) +
                                " m/s (10 x (fastest initial speed + fastest wave speed))")
                        << solver.failure_site();
                    throw RunError(msg.str());
                  }
                if ((s / history_every) % std::max(1UL, n_steps / history_every / 10) == 0)
                  {
                    std::ostringstream row;
                    row << "  t = " << seconds(ledger.time) << "  kinetic " << ledger.kinetic
                        << " J  residual " << ledger.relative_residual();
                    log.print(row.str());
                  }
              }
            else
              {
                const auto step_began = Clock::now();
                solver.step();
                solver_seconds += std::chrono::duration<double>(Clock::now() - step_began).count();
              }
            summary.n_steps     = solver.n_steps();
            summary.n_steps_run = solver.n_steps() - first_step;
            summary.end_time    = solver.time();
            if (sequence)
              {
                const bool all_done =
                  sequence->after_step(solver, history_step ? &ledger : nullptr, wall_seconds());
                if (const unsigned int k = sequence->weight_lifted_in(); k > 0)
                  log.print("  impact " + std::to_string(k) + ": weight lifted away at t = " +
                            seconds(solver.time()) + ", step " + std::to_string(solver.n_steps()));
                if (sequence->stage_ended())
                  {
                    log.print(sequence->report(sequence->results().back(), sequence->results().size() - 1));
                    // the crack pattern and the state after each impact (the last one's below)
                    if (!all_done)
                      {
                        write_vtu(solver.time());
                        impact_checkpoint = impact_checkpoint_file_name(sequence->results().size());
                      }
                  }
                if (all_done)
                  break;
              }
            if ((s + 1) % vtu_every == 0 && s + 1 != n_steps)
              write_vtu(solver.time());
            if (progress.due(s + 1) && s + 1 != n_steps)
              log.print(progress.line(s + 1, solver.time()));
            // after this step's outputs, as a restart from it goes on with the next step
            if (!impact_checkpoint.empty())
              {
                save_checkpoint(speed_bound, impact_checkpoint);
                impact_checkpoint.clear();
              }
            if (s + 1 == n_steps)
              break;
            if (checkpoint_every > 0 && (s + 1) % checkpoint_every == 0)
              save_checkpoint(speed_bound, checkpoint_file_name);
            // a graceful stop, looked at on history steps only
            if (history_step && stop_after_steps > 0 && s + 1 >= stop_after_steps)
              checkpoint::request_stop();
            if (history_step && checkpoint::stop_requested())
              {
                summary.interrupted = true;
                break;
              }
          }
        }
        catch (const std::exception &e)
          {
            // The state the run failed in, for ParaView (in '<dir>.failed'), and where
            // it failed for errors of the passes (a detector's non-finite box, say),
            // which know neither the time nor the site.
            record_costs(Clock::now());
            try
              {
                write_vtu(solver.time());
              }
            catch (const std::exception &)
              {
                // the reason below matters more than the picture
              }
            if (dynamic_cast<const RunError *>(&e) || dynamic_cast<const InputError *>(&e))
              throw;
            throw RunError(std::string(e.what()) + " (in the step from t = " +
                           seconds(solver.time()) + ")" + solver.failure_site());
          }
        if (summary.interrupted)
          {
            if (checkpoint_every == 0 || (solver.n_steps() % checkpoint_every) != 0)
              save_checkpoint(speed_bound, checkpoint_file_name);
            const auto stopped = Clock::now();
            summary.wall_time  = std::chrono::duration<double>(stopped - start).count();
            record_costs(stopped);
            record_fracture();
            if (sequence) // the stages so far, the open one as "interrupted" (its state stays open)
              summary.stages = sequence->results_at_stop(solver, "interrupted", summary.wall_time);
            write_summary(folder.path() + "/summary.json", scene, summary, with_fracture);
            // like a failed run, into '<dir>.failed': '<dir>' keeps the last finished result
            summary.output_folder   = folder.abandon();
            summary.checkpoint_file = summary.output_folder + "/" + checkpoint_file_name;
            const int signal_number = checkpoint::stop_signal();
            log.print("  interrupted" +
                      (signal_number > 0 ? " by signal " + std::to_string(signal_number) : std::string()) +
                      " at t = " + seconds(solver.time()) + ", step " + std::to_string(solver.n_steps()) +
                      "; continue with: rc_fdem --restart " + summary.checkpoint_file + " " + scene.file);
            return summary;
          }
        const auto   steps_done    = Clock::now();
        const double wall_in_steps = std::chrono::duration<double>(steps_done - start).count();
        record_costs(steps_done);
        write_vtu(solver.time());
        save_checkpoint(speed_bound, checkpoint_file_name);
        if (sequence && sequence->all_done()) // the last impact ended by its own criterion
          save_checkpoint(speed_bound, impact_checkpoint_file_name(sequence->results().size()));

        summary.n_steps     = solver.n_steps();
        summary.n_steps_run = solver.n_steps() - first_step;
        summary.end_time    = solver.time();
        summary.wall_time = wall_in_steps;
        if (sequence)
          {
            sequence->close_open_stage(&solver, "end time", wall_in_steps);
            summary.stages = sequence->results();
          }
        record_fracture();
        write_summary(folder.path() + "/summary.json", scene, summary, with_fracture);
        std::ostringstream tail;
        tail << "  energy: kinetic " << ledger.kinetic << " J, strain " << ledger.strain
             << " J, bond " << ledger.bond << " J, viscous " << ledger.viscous
             << " J, fracture " << ledger.fracture << " J, force passes (contact, bars, interlock) stored "
             << ledger.other_stored << " J, dissipated " << ledger.other_dissipated
             << " J, external work " << ledger.external_work
             << (sequence ? " J, weight handling " + std::to_string(ledger.weight_handling) +
                              " J, settling " + std::to_string(ledger.settling) :
                            std::string())
             << " J, residual "
             << ledger.residual() << " J (" << ledger.relative_residual() << " of "
             << ledger.scale << " J)\n"
             << "  " << summary.n_steps_run << " steps in " << wall_in_steps << " s"
             << (first_step > 0 ? " (since the restart at step " + std::to_string(first_step) + ")" :
                                  std::string())
             << ": " << summary.n_triangles * double(summary.n_steps_run) / wall_in_steps
             << " triangle-steps/s; what each effect cost:\n"
             << summary.effect_costs.table(wall_in_steps, summary.n_steps_run);
        for (const auto &p : m.force_passes)
          if (const std::string line = p->report(); !line.empty())
            tail << "\n  " << line;
        tail << "\n  output in " << folder.final_path();
        log.print(tail.str());
        // in the staging folder: the run folder appears complete, pictures included
        if (scene.output.crack_pictures)
          log.print(output::make_crack_pictures(
            crack_picture_request(scene, folder.path(), folder.final_path())));
        folder.commit();
        summary.output_folder   = folder.final_path();
        summary.checkpoint_file = folder.final_path() + "/" + checkpoint_file_name;
        return summary;
      }
    catch (const std::exception &e)
      {
        // The failed run's folder gets its own summary (with the reason) and the log.
        summary.wall_time =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (with_fracture)
          {
            const auto c = joint_counts();
            summary.n_damaged_joints = c.damaged, summary.n_broken_joints = c.broken;
            summary.fracture_dissipation = ledger.fracture;
          }
        if (sequence)
          {
            sequence->close_open_stage(nullptr, "failed", summary.wall_time);
            summary.stages = sequence->results();
          }
        try
          {
            write_summary(folder.path() + "/summary.json", scene, summary, with_fracture, e.what());
            log.print(std::string("  run failed: ") + e.what());
          }
        catch (const std::exception &)
          {
            // the reason is still reported by the caller
          }
        const std::string where = folder.abandon();
        if (dynamic_cast<const InputError *>(&e))
          throw;
        throw RunError(e.what(), where);
      }
  }
} // namespace rc_fdem::app
