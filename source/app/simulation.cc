#include <rc_fdem/app/run_health.h>
#include <rc_fdem/app/run_outputs.h>
#include <rc_fdem/app/run_report.h>
#include <rc_fdem/app/simulation.h>
#include <rc_fdem/base/input_error.h>
#include <rc_fdem/checkpoint/stop_request.h>
#include <rc_fdem/output/crack_pictures.h>
#include <rc_fdem/output/run_log.h>
#include <rc_fdem/time/explicit_solver.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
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

  } // namespace

  using output::seconds_text;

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
                           "dt = " + seconds_text(dt) + " exceeds the critical time step dt_critical = " +
                             seconds_text(dt_critical) + " of this mesh and these materials");
      }
    else
      dt = scene.time.safety_factor * dt_critical;
    // what makes dt absurd (a value past the plausible, a mesh of a zero-area body)
    // shows here, before the run
    if (!(std::isfinite(dt) && dt > 0.0))
      throw InputError(scene.file, "Time/Time step",
                       "the time step is " + seconds_text(dt) + " (dt_critical = " + seconds_text(dt_critical) +
                         "): a material constant, bar or contact entry has an impossible value");
    if (const double n_steps = scene.time.end_time / dt; n_steps > max_steps)
      {
        std::ostringstream problem;
        problem << "t = " << seconds_text(scene.time.end_time) << " at dt = " << seconds_text(dt) << " takes "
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
          problem << "a VTU output every " << seconds_text(scene.output.vtu_interval) << " (at dt = "
                  << seconds_text(dt) << ") to t = " << seconds_text(scene.time.end_time) << " writes "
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
                       "the checkpoint is at t = " + seconds_text(restart->time()) +
                         ", not before 'Time/End time' = " + seconds_text(scene.time.end_time) + " of " + scene.file);
    std::error_code error;
    restart_in_staging = fs::equivalent(source, folder.path(), error);
  }

  /** What one call of run() works with, from the lock to the summary. */
  struct Simulation::ActiveRun
  {
    using Clock = EffectCosts::Clock;

    ActiveRun(const Model &model, const double dt)
      : log(std::cout)
    {
      summary.n_triangles = model.mesh.n_triangles;
      summary.n_joints    = model.mesh.joints.size(); // elastic and concrete
      summary.dt          = dt;
      summary.dt_critical = model.critical.dt_critical;
      summary.dt_row_sum  = model.critical.dt_row_sum;
    }

    double
    wall_seconds() const
    {
      return std::chrono::duration<double>(Clock::now() - start).count();
    }

    output::RunLog            log;
    RunSummary                summary;
    energy::EnergyLedger      ledger; // of the last history step
    const Clock::time_point   start = Clock::now();
    std::vector<NamedState>   extra_state; // saved beside the model: the impact sequence
    std::optional<ExplicitSolver> solver;
    LoopState                 loop; // a restart: what the checkpoint kept of the loop
    std::optional<RunOutputs> outputs;
    std::optional<RunHealth>  health;
    unsigned long             n_steps = 0, history_every = 0, vtu_every = 0, checkpoint_every = 0;
    unsigned long             first_step = 0; // > 0 after a restart
    // what each effect cost: set-up to loop_start, then the solver's own split of its
    // steps, and the rest of the loop (output, checks, the impact sequence)
    Clock::time_point loop_start;
    double            solver_seconds = 0.0;
  };

  RunSummary
  Simulation::run()
  {
    // the lock; an InputError here leaves everything as it was
    if (folder.create(restart_in_staging))
      restart->set_folder(folder.failed_path()); // the killed run's folder became .failed
    ActiveRun run(the_model, dt);
    open_log(run);
    try
      {
        carry_earlier_outputs(run);
        make_solver(run);
        plan_steps(run);
        run.log.print(run_header(scene, the_model, run.solver->n_threads(), dt, run.n_steps,
                                 folder.final_path(), folder.path()));
        if (restart)
          run.log.print("  restarted from " + restart->file() + " (written by " + restart->written_by() +
                        ") at t = " + seconds_text(restart->time()) + ", step " +
                        std::to_string(restart->steps()));
        open_outputs(run);
        integrate(run);
        return run.summary.interrupted ? stop_interrupted(run) : finish(run);
      }
    catch (const std::exception &e)
      {
        fail(run, e);
      }
  }

  void
  Simulation::open_log(ActiveRun &run)
  {
    // a restart goes on with the earlier run's log
    const bool earlier_log = restart && std::filesystem::is_regular_file(restart->folder() + "/log.txt");
    if (earlier_log)
      std::filesystem::copy_file(restart->folder() + "/log.txt", folder.path() + "/log.txt");
    run.log.attach_file(folder.path() + "/log.txt", earlier_log);
  }

  void
  Simulation::carry_earlier_outputs(ActiveRun &)
  {
    namespace fs = std::filesystem;
    fs::copy_file(scene.file, folder.path() + "/scene.prm", fs::copy_options::overwrite_existing);
    if (!restart)
      return;
    // the outputs up to the checkpoint go on in this run's folder
    for (const auto &name : restart->earlier_outputs())
      fs::copy_file(restart->folder() + "/" + name, folder.path() + "/" + name,
                    fs::copy_options::overwrite_existing);
    // and the checkpoints of the impacts ended before it, where they are beside it
    // (the earlier run's folder is replaced once this run finishes)
    for (unsigned int k = 1; sequence && k <= sequence->results().size(); ++k)
      if (const std::string name = impact_checkpoint_file_name(k);
          fs::is_regular_file(restart->folder() + "/" + name))
        fs::copy_file(restart->folder() + "/" + name, folder.path() + "/" + name,
                      fs::copy_options::overwrite_existing);
  }

  void
  Simulation::make_solver(ActiveRun &run)
  {
    Model                   &m = the_model;
    // The loads are summed in the order of the effects' table (effects.h:
    // contact, interlock, bars), then the settling damping (in the triangle pass); another
    // order moves the last bits.
    std::vector<ForcePass *> passes;
    for (auto &p : m.force_passes)
      passes.push_back(p.get());
    if (sequence)
      run.extra_state.push_back({ImpactSequence::checkpoint_name, &*sequence});
    run.solver.emplace(SolverParts{m.triangles, m.joints, m.bond_law, m.slots, m.state, m.constraints,
                                   m.mesh.reference_x, m.mesh.reference_y, m.damping, m.gravity,
                                   m.gravity_x, m.gravity_y, &m.fracture_groups, passes, &m.loads,
                                   sequence ? sequence->settling_rate() : nullptr},
                       dt, n_threads);
    run.summary.n_threads = run.solver->n_threads();
    if (restart)
      {
        restart->load(m, *run.solver, run.loop, run.extra_state);
        run.summary.max_relative_residual   = run.loop.max_relative_residual;
        run.summary.final_relative_residual = run.loop.final_relative_residual;
        run.ledger                          = run.loop.ledger;
      }
    run.first_step = run.solver->n_steps();
  }

  void
  Simulation::plan_steps(ActiveRun &run) const
  {
    // every round(interval / dt) steps, at least every step
    const auto every = [&](const double interval, const unsigned long otherwise) {
      return interval > 0.0 ? std::max(1UL, static_cast<unsigned long>(std::llround(interval / dt))) :
                              otherwise;
    };
    run.n_steps          = static_cast<unsigned long>(std::ceil(scene.time.end_time / dt - 1e-9));
    run.history_every    = every(scene.output.history_interval, 100UL);
    run.vtu_every        = every(scene.output.vtu_interval, run.n_steps);
    run.checkpoint_every = every(scene.output.checkpoint_interval, 0UL);
  }

  void
  Simulation::open_outputs(ActiveRun &run)
  {
    run.outputs.emplace(scene, the_model, sequence ? &*sequence : nullptr, folder.path(),
                        restart ? &run.loop : nullptr);
    if (!restart)
      run.outputs->write_vtu(0.0);
    if (restart)
      run.health.emplace(scene, run.loop.speed_bound);
    else
      run.health.emplace(scene, the_model);
  }

  void
  Simulation::save_checkpoint(ActiveRun &run, const std::string &file_name)
  {
    const auto began = std::chrono::steady_clock::now();
    LoopState  now;
    run.outputs->records(now);
    now.max_relative_residual   = run.summary.max_relative_residual;
    now.final_relative_residual = run.summary.final_relative_residual;
    now.speed_bound             = run.health->speed_bound();
    now.ledger                  = run.ledger;
    const auto bytes = write_checkpoint(folder.path(), file_name, scene, the_model, *run.solver, now,
                                        run.extra_state);
    char line[512];
    std::snprintf(line, sizeof line, "  checkpoint at t = %.4g s, step %lu: %s, %.3g MB in %.3g s",
                  run.solver->time(), run.solver->n_steps(), file_name.c_str(), bytes / 1e6,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count());
    run.log.print(line);
  }

  void
  Simulation::record_costs(ActiveRun &run, const EffectCosts::Clock::time_point end) const
  {
    const auto between = [](const auto a, const auto b) {
      return std::chrono::duration<double>(b - a).count();
    };
    EffectCosts costs;
    costs.charge(costs.add("set-up (solver, first output)"), between(run.start, run.loop_start));
    costs.append(run.solver->effect_costs());
    costs.charge(costs.add("output, checks, run control"),
                 between(run.loop_start, end) - run.solver_seconds);
    run.summary.effect_costs = costs;
  }

  void
  Simulation::record_fracture(ActiveRun &run) const
  {
    if (the_model.fracture_groups.empty())
      return;
    const auto c = count_joints(the_model);
    run.summary.n_damaged_joints = c.damaged, run.summary.n_broken_joints = c.broken;
    run.summary.fracture_dissipation = run.ledger.fracture;
    write_breaks(folder.path() + "/breaks.csv", the_model);
  }

  void
  Simulation::record_energy(ActiveRun &run) const
  {
    // with_ledger: a history step of this process evaluated the ledger and the passes' terms
    run.summary.ledger = run.ledger;
    if (run.solver)
      run.summary.pass_energies = run.solver->pass_energies();
  }

  void
  Simulation::integrate(ActiveRun &run)
  {
    using Clock = ActiveRun::Clock;
    ExplicitSolver       &solver = *run.solver;
    const unsigned long   n_steps = run.n_steps, history_every = run.history_every;
    output::ProgressMeter progress(n_steps, dt, progress_interval, run.first_step);
    run.loop_start = Clock::now();
    const auto timed = [&](auto &&step) {
      const auto began = Clock::now();
      step();
      run.solver_seconds += std::chrono::duration<double>(Clock::now() - began).count();
    };
    try
      {
        std::string impact_checkpoint; // to write at the end of this step: an impact ended
        for (unsigned long s = solver.n_steps(); s < n_steps; ++s)
          {
            const bool history_step = s % history_every == 0 || s + 1 == n_steps;
            if (history_step)
              {
                run.outputs->sample_positions();
                timed([&] { run.ledger = solver.step_with_energy(); });
                if (sequence)
                  sequence->complete_ledger(run.ledger);
                run.summary.with_ledger = true;
                run.outputs->write_history(s, run.ledger);
                run.summary.max_relative_residual =
                  std::max(run.summary.max_relative_residual, run.ledger.relative_residual());
                run.summary.final_relative_residual = run.ledger.relative_residual();
                run.health->check(run.ledger, solver);
                if ((s / history_every) % std::max(1UL, n_steps / history_every / 10) == 0)
                  {
                    std::ostringstream row;
                    row << "  t = " << seconds_text(run.ledger.time) << "  kinetic " << run.ledger.kinetic
                        << " J  residual " << run.ledger.relative_residual();
                    run.log.print(row.str());
                  }
              }
            else
              timed([&] { solver.step(); });
            run.summary.n_steps     = solver.n_steps();
            run.summary.n_steps_run = solver.n_steps() - run.first_step;
            run.summary.end_time    = solver.time();
            if (sequence)
              {
                const bool all_done =
                  sequence->after_step(solver, run.wall_seconds());
                if (const unsigned int k = sequence->weight_lifted_in(); k > 0)
                  run.log.print("  impact " + std::to_string(k) + ": weight lifted away at t = " +
                                seconds_text(solver.time()) + ", step " + std::to_string(solver.n_steps()));
                if (const unsigned int k = sequence->settling_started_in(); k > 0)
                  run.log.print("  impact " + std::to_string(k) + ": the beam's rebound ended; settling from t = " +
                                seconds_text(solver.time()) + ", step " + std::to_string(solver.n_steps()));
                if (sequence->stage_ended())
                  {
                    run.log.print(sequence->report(sequence->results().back(), sequence->results().size() - 1));
                    if (!all_done && sequence->last_placement_raise() > 0.0)
                      {
                        char line[200];
                        std::snprintf(line, sizeof line,
                                      "  impact %zu: fragments of an earlier impact lay in the drop-weight's "
                                      "starting place; it starts %.1f mm higher",
                                      sequence->results().size() + 1, 1e3 * sequence->last_placement_raise());
                        run.log.print(line);
                      }
                    // the crack pattern and the state after each impact (the last one's in finish())
                    if (!all_done)
                      {
                        run.outputs->write_vtu(solver.time());
                        impact_checkpoint = impact_checkpoint_file_name(sequence->results().size());
                      }
                  }
                if (all_done)
                  break;
              }
            if ((s + 1) % run.vtu_every == 0 && s + 1 != n_steps)
              run.outputs->write_vtu(solver.time());
            if (progress.due(s + 1) && s + 1 != n_steps)
              run.log.print(progress.line(s + 1, solver.time()));
            // after this step's outputs, as a restart from it goes on with the next step
            if (!impact_checkpoint.empty())
              {
                save_checkpoint(run, impact_checkpoint);
                impact_checkpoint.clear();
              }
            if (s + 1 == n_steps)
              break;
            if (run.checkpoint_every > 0 && (s + 1) % run.checkpoint_every == 0)
              save_checkpoint(run, checkpoint_file_name);
            // a graceful stop, looked at on history steps only
            if (history_step && stop_after_steps > 0 && s + 1 >= stop_after_steps)
              checkpoint::request_stop();
            if (history_step && checkpoint::stop_requested())
              {
                run.summary.interrupted = true;
                break;
              }
          }
      }
    catch (const std::exception &e)
      {
        // The state the run failed in, for ParaView (in '<dir>.failed'), and where it
        // failed for errors of the passes (a detector's non-finite box, say), which
        // know neither the time nor the site.
        record_costs(run, Clock::now());
        try
          {
            run.outputs->write_vtu(solver.time());
          }
        catch (const std::exception &)
          {
            // the reason below matters more than the picture
          }
        if (dynamic_cast<const RunError *>(&e) || dynamic_cast<const InputError *>(&e))
          throw;
        throw RunError(std::string(e.what()) + " (in the step from t = " + seconds_text(solver.time()) + ")" +
                       solver.failure_site());
      }
  }

  RunSummary
  Simulation::stop_interrupted(ActiveRun &run)
  {
    const ExplicitSolver &solver = *run.solver;
    if (run.checkpoint_every == 0 || (solver.n_steps() % run.checkpoint_every) != 0)
      save_checkpoint(run, checkpoint_file_name);
    const auto stopped  = ActiveRun::Clock::now();
    run.summary.wall_time = std::chrono::duration<double>(stopped - run.start).count();
    record_costs(run, stopped);
    record_fracture(run);
    if (sequence) // the stages so far, the open one as "interrupted" (its state stays open)
      run.summary.stages = sequence->results_at_stop(solver, "interrupted", run.summary.wall_time);
    record_energy(run);
    write_summary(folder.path() + "/summary.json", scene, run.summary, !the_model.fracture_groups.empty());
    // like a failed run, into '<dir>.failed': '<dir>' keeps the last finished result
    run.summary.output_folder   = folder.abandon();
    run.summary.checkpoint_file = run.summary.output_folder + "/" + checkpoint_file_name;
    const int signal_number     = checkpoint::stop_signal();
    run.log.print("  interrupted" +
                  (signal_number > 0 ? " by signal " + std::to_string(signal_number) : std::string()) +
                  " at t = " + seconds_text(solver.time()) + ", step " + std::to_string(solver.n_steps()) +
                  "; continue with: rc_fdem --restart " + run.summary.checkpoint_file + " " + scene.file);
    return run.summary;
  }

  RunSummary
  Simulation::finish(ActiveRun &run)
  {
    ExplicitSolver &solver        = *run.solver;
    const auto      steps_done    = ActiveRun::Clock::now();
    const double    wall_in_steps = std::chrono::duration<double>(steps_done - run.start).count();
    record_costs(run, steps_done);
    run.outputs->write_vtu(solver.time());
    save_checkpoint(run, checkpoint_file_name);
    if (sequence && sequence->all_done()) // the last impact ended by its own criterion
      save_checkpoint(run, impact_checkpoint_file_name(sequence->results().size()));

    RunSummary &summary = run.summary;
    summary.n_steps     = solver.n_steps();
    summary.n_steps_run = solver.n_steps() - run.first_step;
    summary.end_time    = solver.time();
    summary.wall_time   = wall_in_steps;
    if (sequence)
      {
        sequence->close_open_stage(&solver, "end time", wall_in_steps);
        summary.stages = sequence->results();
      }
    record_fracture(run);
    record_energy(run);
    write_summary(folder.path() + "/summary.json", scene, summary, !the_model.fracture_groups.empty());
    run.log.print(run_tail(run.ledger, summary, run.first_step, the_model, sequence.has_value(),
                           folder.final_path()));
    // in the staging folder: the run folder appears complete, pictures included
    if (scene.output.crack_pictures)
      run.log.print(output::make_crack_pictures(
        crack_picture_request(scene, folder.path(), folder.final_path())));
    folder.commit();
    summary.output_folder   = folder.final_path();
    summary.checkpoint_file = folder.final_path() + "/" + checkpoint_file_name;
    return summary;
  }

  void
  Simulation::fail(ActiveRun &run, const std::exception &e)
  {
    // The failed run's folder gets its own summary (with the reason) and the log.
    RunSummary &summary = run.summary;
    summary.wall_time   = run.wall_seconds();
    if (!the_model.fracture_groups.empty())
      {
        const auto c = count_joints(the_model);
        summary.n_damaged_joints = c.damaged, summary.n_broken_joints = c.broken;
        summary.fracture_dissipation = run.ledger.fracture;
      }
    if (sequence)
      {
        sequence->close_open_stage(nullptr, "failed", summary.wall_time);
        summary.stages = sequence->results();
      }
    try
      {
        record_energy(run);
        write_summary(folder.path() + "/summary.json", scene, summary, !the_model.fracture_groups.empty(),
                      e.what());
        run.log.print(std::string("  run failed: ") + e.what());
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
} // namespace rc_fdem::app
