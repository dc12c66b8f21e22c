#include <rc_fdem/app/impact_sequence.h>
#include <rc_fdem/checkpoint/checkpoint_file.h>
#include <rc_fdem/contact/contact_pass.h>
#include <rc_fdem/loading/placement.h>
#include <rc_fdem/time/explicit_solver.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace rc_fdem::app
{
  namespace
  {
    using checkpoint::CheckpointError;

    // A list of stage records in a checkpoint: their numbers as one array each of
    // reals and counts (a fixed number per stage), the end reasons one per line.
    constexpr unsigned int reals_per_stage = 15, counts_per_stage = 4;

    void
    write_stages(checkpoint::CheckpointWriter &file, const std::string &prefix,
                 const std::vector<StageResult> &stages)
    {
      std::vector<double>        reals;
      std::vector<unsigned long> counts;
      std::string                reasons;
      for (const StageResult &r : stages)
        {
          reals.insert(reals.end(), {r.drop_mass, r.start_time, r.end_time, r.weight_lifted_at,
                                     r.peak_midspan_displacement, r.time_of_peak,
                                     r.residual_midspan_displacement, r.peak_impact_force,
                                     r.peak_support_reaction, r.energy_residual, r.settling_energy,
                                     r.wall_time, r.peak_impact_force_load_cell,
                                     r.peak_support_reaction_load_cell, r.settling_started_at});
          counts.insert(counts.end(), {r.start_step, r.end_step, r.broken_joints, r.yielded_bars});
          reasons += r.end_reason + '\n';
        }
      file.write(prefix + "/count", static_cast<unsigned int>(stages.size()));
      file.write(prefix + "/reals", reals);
      file.write(prefix + "/counts", counts);
      file.write(prefix + "/end_reasons", reasons);
    }

    std::vector<StageResult>
    read_stages(const checkpoint::CheckpointReader &file, const std::string &prefix)
    {
      const auto                 n = file.read_value<unsigned int>(prefix + "/count");
      std::vector<double>        reals;
      std::vector<unsigned long> counts;
      file.read_sized(prefix + "/reals", reals, reals_per_stage * n);
      file.read_sized(prefix + "/counts", counts, counts_per_stage * n);
      std::istringstream       reasons(file.read_string(prefix + "/end_reasons"));
      std::vector<StageResult> stages(n);
      for (unsigned int k = 0; k < n; ++k)
        {
          StageResult  &r = stages[k];
          const double *a = &reals[reals_per_stage * k];
          r.drop_mass = a[0], r.start_time = a[1], r.end_time = a[2], r.weight_lifted_at = a[3];
          r.peak_midspan_displacement = a[4], r.time_of_peak = a[5];
          r.residual_midspan_displacement = a[6], r.peak_impact_force = a[7];
          r.peak_support_reaction = a[8], r.energy_residual = a[9], r.settling_energy = a[10];
          r.wall_time = a[11], r.peak_impact_force_load_cell = a[12];
          r.peak_support_reaction_load_cell = a[13], r.settling_started_at = a[14];
          const unsigned long *c = &counts[counts_per_stage * k];
          r.start_step = c[0], r.end_step = c[1];
          r.broken_joints = static_cast<unsigned int>(c[2]), r.yielded_bars = static_cast<unsigned int>(c[3]);
          if (!std::getline(reasons, r.end_reason))
            throw CheckpointError("dataset '" + prefix + "/end_reasons' does not hold one line per stage");
        }
      return stages;
    }
  } // namespace

  ImpactSequence::ImpactSequence(const Scene &scene, Model &model, const double dt)
    : scene(scene)
    , model(model)
    , dt(dt)
    , input(scene.impacts)
    , probe_motion(std::max(1L, std::lround(slow_motion_window / dt)), dt)
  {
    const auto &body_of = model.mesh.triangle_body;
    const unsigned int n_tri = model.mesh.n_triangles;
    for (unsigned int a = 0; a < 3; ++a)
      for (unsigned int e = 0; e < n_tri; ++e)
        {
          const unsigned int node = a * n_tri + e;
          if (body_of[e] == input.drop_weight)
            weight_nodes.push_back(node);
          else if (body_of[e] == input.plate)
            plate_nodes.push_back(node);
        }
    for (unsigned int b = 0; b < scene.bodies.size(); ++b)
      if (scene.bodies[b].role == BodyRole::support)
        support_bodies.push_back(b);
    for (const unsigned int i : weight_nodes)
      {
        weight_base_mass.push_back(model.state.mass[i]);
        base_mass += model.state.mass[i];
      }
    window_steps = std::max(1L, std::lround(load_cell_interval / dt));
    impulse_ring.assign(window_steps * (1 + support_bodies.size()), 0.0);
    place_weight(0, true);
    start_stage(nullptr, 0.0);
    probe_motion.restart(midspan_displacement());
  }

  void
  ImpactSequence::current_impulses(std::vector<double> &impulses) const
  {
    // as the forces: downward on the plate, upward on the supports
    impulses.assign(1 + support_bodies.size(), 0.0);
    if (!model.contact)
      return;
    double ix, iy;
    model.contact->impulse_between(input.drop_weight, input.plate, ix, iy);
    impulses[0] = -iy;
    for (unsigned int s = 0; s < support_bodies.size(); ++s)
      for (unsigned int b = 0; b < scene.bodies.size(); ++b)
        if (b != support_bodies[s])
          {
            model.contact->impulse_between(b, support_bodies[s], ix, iy);
            impulses[1 + s] -= iy;
          }
  }

  void
  ImpactSequence::fill_impulse_ring()
  {
    // a stage's first interval is measured from its start (the weight above the plate)
    std::vector<double> now;
    current_impulses(now);
    for (unsigned int k = 0; k < window_steps; ++k)
      std::copy(now.begin(), now.end(), impulse_ring.begin() + k * now.size());
    ring_position = 0;
  }

  void
  ImpactSequence::history_names(std::vector<std::string> &names) const
  {
    names.push_back("stage");
    names.push_back("weight_handling_J");
    names.push_back("settling_J");
  }

  void
  ImpactSequence::history_values(std::vector<double> &values) const
  {
    values.push_back(stage + 1);
    values.push_back(weight_handling);
    values.push_back(settling.removed_energy());
  }

  void
  ImpactSequence::complete_ledger(energy::EnergyLedger &ledger)
  {
    ledger.weight_handling = weight_handling;
    ledger.settling        = settling.removed_energy();
    ledger.scale           = std::max(ledger.scale, energy_scale);
    ledger.update_scale();
    energy_scale            = ledger.scale;
    open.energy_residual    = std::max(open.energy_residual, ledger.relative_residual());
  }

  double
  ImpactSequence::midspan_displacement() const
  {
    return model.probes[input.probe].value(model.mesh, model.state, model.constraints);
  }

  double
  ImpactSequence::midspan_velocity() const
  {
    const auto &nodes = model.probes[input.probe].nodes;
    double      v     = 0.0;
    for (const unsigned int i : nodes)
      v += model.state.vy[i];
    return nodes.empty() ? 0.0 : v / nodes.size();
  }

  // What the ledger counts of the whole model's stored energy and of the weight's
  // kinetic energy and gravity work; moving the weight changes it by the handling work.
  double
  ImpactSequence::weight_energy_terms(const ExplicitSolver &solver) const
  {
    const NodalState &s = model.state;
    double kinetic = 0.0, gravity_work = 0.0;
    for (const unsigned int i : weight_nodes)
      {
        kinetic += 0.5 * s.mass[i] * (s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i]);
        if (model.gravity)
          gravity_work += s.mass[i] * (model.gravity_x * (s.x[i] - model.mesh.reference_x[i]) +
                                       model.gravity_y * (s.y[i] - model.mesh.reference_y[i]));
      }
    return solver.elastic_energy() + kinetic - gravity_work;
  }

  void
  ImpactSequence::place_weight(const unsigned int k, const bool initial)
  {
    const ImpactStageInput &in = input.stages[k];
    NodalState             &s  = model.state;
    double plate_top = -std::numeric_limits<double>::infinity();
    for (const unsigned int i : plate_nodes)
      plate_top = std::max(plate_top, s.y[i]);
    loading::PlacementBox box{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                              std::numeric_limits<double>::infinity(), 0.0};
    double                top = -std::numeric_limits<double>::infinity();
    for (const unsigned int i : weight_nodes)
      {
        box.x_min  = std::min(box.x_min, model.mesh.reference_x[i]);
        box.x_max  = std::max(box.x_max, model.mesh.reference_x[i]);
        box.bottom = std::min(box.bottom, model.mesh.reference_y[i]);
        top        = std::max(top, model.mesh.reference_y[i]);
      }
    const double bottom = box.bottom;
    box.height          = top - bottom;
    // the weight's reference shape, its bottom `gap` above the plate (or above the
    // fragments an earlier impact left in its place), at rest relative to itself, moving
    // down; the same shape with the density scaled to the mass
    box.bottom          = plate_top + in.gap;
    const double placed = initial ? box.bottom : loading::clear_bottom(s, weight_nodes, box, in.gap);
    placement_raise     = placed - box.bottom;
    const double lift   = placed - bottom;
    const double scale = in.mass / base_mass;
    for (unsigned int j = 0; j < weight_nodes.size(); ++j)
      {
        const unsigned int i = weight_nodes[j];
        if (initial) // the state at t = 0 is the reference
          model.mesh.reference_y[i] += lift;
        s.x[i]    = model.mesh.reference_x[i];
        s.y[i]    = initial ? model.mesh.reference_y[i] : model.mesh.reference_y[i] + lift;
        s.vx[i]   = 0.0;
        s.vy[i]   = -in.speed;
        s.mass[i] = scale * weight_base_mass[j];
        s.inverse_mass_x[i] = s.inverse_mass_y[i] = 1.0 / s.mass[i];
      }
  }

  void
  ImpactSequence::lift_weight(const ExplicitSolver &solver)
  {
    const double before = weight_energy_terms(solver);
    NodalState  &s      = model.state;
    for (const unsigned int i : weight_nodes)
      {
        // a rigid lift keeps its shape (and stored energy); held: inverse mass 0
        s.y[i] += input.removal_lift;
        s.vx[i] = s.vy[i]   = 0.0;
        s.inverse_mass_x[i] = s.inverse_mass_y[i] = 0.0;
      }
    weight_handling += weight_energy_terms(solver) - before;
    open.weight_lifted_at = solver.time();
    lifted_in             = stage + 1;
    phase                 = Phase::settling;
    const ImpactStageInput &in            = input.stages[stage];
    const unsigned int      rebounds      = in.settling_rebounds();
    // between two rebounds the beam must move down faster than it would at rest
    const double descent_speed = in.rest_midspan_velocity;
    if (in.settling_method == SettlingMethod::kinetic)
      settling.switch_on_kinetic(rebounds, descent_speed);
    else
      settling.switch_on_viscous(in.settling_damping, rebounds, descent_speed);
    open.settling_started_at = rebounds > 0 ? -1.0 : solver.time();
  }

  void
  ImpactSequence::start_stage(const ExplicitSolver *solver, const double wall_time)
  {
    open                   = StageResult{};
    open.drop_mass         = input.stages[stage].mass;
    open.start_time        = solver ? solver->time() : 0.0;
    open.start_step        = solver ? solver->n_steps() : 0;
    phase                  = Phase::impact;
    struck                 = false;
    rest_since             = -1.0;
    settling_at_start      = settling.removed_energy();
    wall_at_start          = wall_time;
    fill_impulse_ring();
  }

  void
  ImpactSequence::end_stage(const ExplicitSolver &solver, const std::string &reason, const double wall_time)
  {
    if (phase == Phase::impact) // still on the plate: lifted now
      lift_weight(solver);
    open = open_stage_ending_now(solver, reason, wall_time);
    settling.switch_off();
    finished.push_back(open);
    just_ended = true;
  }

  StageResult
  ImpactSequence::open_stage_ending_now(const ExplicitSolver &solver, const std::string &reason,
                                        const double wall_time) const
  {
    StageResult r = open;
    r.end_time    = solver.time();
    r.end_step    = solver.n_steps();
    r.end_reason  = reason;
    r.residual_midspan_displacement = -midspan_displacement();
    r.broken_joints = 0;
    for (const auto &g : model.fracture_groups)
      r.broken_joints += g.broken.size();
    r.yielded_bars = 0;
    if (model.rebar)
      {
        // yielded where the steel yields: in the elements, and at the cracks it crosses
        for (unsigned int e = 0; e < model.rebar->elements.n; ++e)
          r.yielded_bars += model.rebar->element_state(e) >= 1.0;
        r.yielded_bars += model.rebar->n_yielded_joints();
      }
    if (model.bonded_bars)
      {
        const auto &S = model.bonded_bars->segments;
        for (unsigned int k = 0; k < S.n; ++k)
          r.yielded_bars += S.steel[k].plastic_strain != 0.0 || S.steel[k].ruptured;
      }
    r.settling_energy = settling.removed_energy() - settling_at_start;
    r.wall_time       = wall_time - wall_at_start;
    return r;
  }

  std::vector<StageResult>
  ImpactSequence::results_at_stop(const ExplicitSolver &solver, const std::string &reason,
                                  const double wall_time) const
  {
    std::vector<StageResult> all = finished;
    if (!done)
      all.push_back(open_stage_ending_now(solver, reason, wall_time));
    return all;
  }

  bool
  ImpactSequence::after_step(const ExplicitSolver &solver,
                             const double wall_time)
  {
    just_ended     = false;
    lifted_in      = 0;
    started_in     = 0;
    last_wall_time = wall_time;
    if (done)
      return true;
    // what the viscous settling took in this step (0 where it was off)
    settling.book_viscous_work(solver.mass_damping_work());
    const double t = solver.time();
    // samples of this step: the forces were those of x(n), the probe is at x(n + 1)
    const double midspan = midspan_displacement();
    probe_motion.push(midspan);
    if (-midspan > open.peak_midspan_displacement)
      open.peak_midspan_displacement = -midspan, open.time_of_peak = t - open.start_time;
    double impact_force = 0.0;
    if (model.contact)
      {
        double fx, fy;
        model.contact->force_between(input.drop_weight, input.plate, fx, fy);
        impact_force = -fy;
        for (const unsigned int support : support_bodies)
          {
            double reaction = 0.0;
            for (unsigned int b = 0; b < scene.bodies.size(); ++b)
              if (b != support)
                {
                  model.contact->force_between(b, support, fx, fy);
                  reaction -= fy;
                }
            open.peak_support_reaction = std::max(open.peak_support_reaction, reaction);
          }
      }
    open.peak_impact_force = std::max(open.peak_impact_force, impact_force);
    if (model.contact)
      {
        // the means over the last load-cell interval: (I(t) - I(t - interval)) / interval
        std::vector<double> &now = impulses_now;
        current_impulses(now);
        double *const oldest = &impulse_ring[ring_position * now.size()];
        const double  span   = window_steps * dt;
        open.peak_impact_force_load_cell = std::max(open.peak_impact_force_load_cell, (now[0] - oldest[0]) / span);
        for (unsigned int s = 1; s < now.size(); ++s)
          open.peak_support_reaction_load_cell =
            std::max(open.peak_support_reaction_load_cell, (now[s] - oldest[s]) / span);
        std::copy(now.begin(), now.end(), oldest);
        ring_position = ring_position + 1 == window_steps ? 0 : ring_position + 1;
      }

    const ImpactStageInput &in = input.stages[stage];
    if (phase == Phase::settling)
      {
        // the rebound's end; the kinetic form's resets
        const bool waited = settling.waiting_for_rebound();
        if (settling.after_step(model.state, dt, probe_motion.velocity()))
          for (const auto &pass : model.force_passes)
            settling.book_reset_of_own_nodes(pass->stop_own_nodes(dt));
        if (waited && !settling.waiting_for_rebound())
          open.settling_started_at = t, started_in = stage + 1;
      }
    if (phase == Phase::impact)
      {
        struck = struck || impact_force > 0.0;
        double momentum = 0.0;
        for (const unsigned int i : weight_nodes)
          momentum += model.state.mass[i] * model.state.vy[i];
        // rebounded: off the plate and rising
        if (struck && impact_force == 0.0 && momentum > 0.0)
          lift_weight(solver);
      }
    else if (in.ends_at_rest())
      {
        // tested at every step, not on history rows only: the output must not move the
        // end of a stage (and so the state the next impact meets); the kinetic energy
        // (of v(n + 1/2), a pass over the nodes) only once the midspan is slow
        const auto kinetic_energy = [&] {
          // summed by the triangle pass where the viscous settling ran in it
          const auto &summed = solver.kinetic_energy_after_damped_step();
          return summed ? *summed : loading::kinetic_energy(model.state, false);
        };
        const bool calm = std::abs(midspan_velocity()) < in.rest_midspan_velocity &&
                          kinetic_energy() < in.rest_kinetic_energy;
        if (!calm)
          rest_since = -1.0;
        else if (rest_since < 0.0)
          rest_since = t;
        if (calm && t - rest_since >= in.rest_time - 0.5 * dt)
          end_stage(solver, "at rest", wall_time);
      }
    if (!just_ended && in.maximum_duration > 0.0 && t - open.start_time >= in.maximum_duration - 0.5 * dt)
      end_stage(solver, "maximum duration", wall_time);
    if (just_ended)
      {
        if (stage + 1 == input.stages.size())
          {
            done = true;
            return true;
          }
        ++stage;
        const double before = weight_energy_terms(solver);
        place_weight(stage, false);
        weight_handling += weight_energy_terms(solver) - before;
        start_stage(&solver, wall_time);
      }
    return false;
  }

  void
  ImpactSequence::close_open_stage(const ExplicitSolver *solver, const std::string &reason,
                                   const double wall_time)
  {
    if (done)
      return;
    if (solver)
      {
        phase = Phase::settling; // a stopped run's weight stays where it is
        end_stage(*solver, reason, wall_time);
      }
    else
      {
        open.end_reason = reason;
        finished.push_back(open);
      }
    done = true;
  }

  void
  ImpactSequence::save(checkpoint::CheckpointWriter &file, const std::string &prefix) const
  {
    checkpoint::Scope out(file, prefix);
    out.write("n_stages", static_cast<unsigned int>(input.stages.size()));
    out.write("stage", stage);
    out.write("phase", static_cast<unsigned int>(phase));
    out.write("flags", std::vector<unsigned int>{struck, just_ended, done});
    // the open stage's wall time so far (negative start): the restarted run's clock starts at 0
    out.write("times", std::vector<double>{rest_since, settling_at_start, wall_at_start - last_wall_time});
    out.write("weight_handling", weight_handling);
    out.write("energy_scale", energy_scale);
    // the weight's masses (the stage's drop mass) and inverse masses (0: lifted and held)
    std::vector<double> mass, inverse_x, inverse_y;
    for (const unsigned int i : weight_nodes)
      {
        mass.push_back(model.state.mass[i]);
        inverse_x.push_back(model.state.inverse_mass_x[i]);
        inverse_y.push_back(model.state.inverse_mass_y[i]);
      }
    out.write("weight/mass", mass);
    out.write("weight/inverse_mass_x", inverse_x);
    out.write("weight/inverse_mass_y", inverse_y);
    write_stages(file, prefix + "/open", {open});
    write_stages(file, prefix + "/finished", finished);
    out.write("impulse_ring", impulse_ring);
    out.write("ring_position", ring_position);
    settling.save(file, prefix + "/settling");
    probe_motion.save(file, prefix + "/probe_motion");
  }

  void
  ImpactSequence::load(const checkpoint::CheckpointReader &file, const std::string &prefix)
  {
    const checkpoint::Scope in(file, prefix);
    if (!file.has(prefix + "/stage"))
      throw CheckpointError("it holds no state of the impact sequence (written by a version that did "
                            "not checkpoint sequences)");
    const auto n_stages = in.read_value<unsigned int>("n_stages");
    if (n_stages != input.stages.size())
      throw CheckpointError("a checkpoint of a sequence of " + std::to_string(n_stages) +
                            " impacts; the scene has " + std::to_string(input.stages.size()));
    stage = in.read_value<unsigned int>("stage");
    const auto stored_phase = in.read_value<unsigned int>("phase");
    if (stage >= n_stages || stored_phase > static_cast<unsigned int>(Phase::settling))
      throw CheckpointError("its impact-sequence state is damaged (stage " + std::to_string(stage + 1) +
                            ", phase " + std::to_string(stored_phase) + ")");
    phase = static_cast<Phase>(stored_phase);
    std::vector<unsigned int> flags;
    in.read_sized("flags", flags, 3);
    struck = flags[0] != 0, just_ended = flags[1] != 0, done = flags[2] != 0;
    std::vector<double> times;
    in.read_sized("times", times, 3);
    rest_since = times[0], settling_at_start = times[1], wall_at_start = times[2];
    last_wall_time  = 0.0;
    weight_handling = in.read_value<double>("weight_handling");
    energy_scale    = in.read_value<double>("energy_scale");
    std::vector<double> mass, inverse_x, inverse_y;
    in.read_sized("weight/mass", mass, weight_nodes.size());
    in.read_sized("weight/inverse_mass_x", inverse_x, weight_nodes.size());
    in.read_sized("weight/inverse_mass_y", inverse_y, weight_nodes.size());
    for (unsigned int j = 0; j < weight_nodes.size(); ++j)
      {
        const unsigned int i        = weight_nodes[j];
        model.state.mass[i]           = mass[j];
        model.state.inverse_mass_x[i] = inverse_x[j];
        model.state.inverse_mass_y[i] = inverse_y[j];
      }
    const auto opened = read_stages(file, prefix + "/open");
    if (opened.size() != 1)
      throw CheckpointError("dataset '" + prefix + "/open' does not hold one stage");
    open     = opened.front();
    finished = read_stages(file, prefix + "/finished");
    if (finished.size() > n_stages || (!done && finished.size() != stage))
      throw CheckpointError("its impact-sequence state is damaged (" + std::to_string(finished.size()) +
                            " finished stages at stage " + std::to_string(stage + 1) + ")");
    in.read_sized("impulse_ring", impulse_ring, impulse_ring.size());
    ring_position = in.read_value<unsigned int>("ring_position");
    if (ring_position >= window_steps)
      throw CheckpointError("its impact-sequence state is damaged (load-cell window position " +
                            std::to_string(ring_position) + " of " + std::to_string(window_steps) + ")");
    settling.load(file, prefix + "/settling");
    probe_motion.load(file, prefix + "/probe_motion");
  }

  std::string
  ImpactSequence::report(const StageResult &r, const unsigned int k) const
  {
    char buffer[512];
    std::snprintf(buffer, sizeof buffer,
                  "  impact %u (%.0f kg) ended at t = %.4g s (%s): peak midspan deflection %.2f mm "
                  "at %.2f ms, residual %.2f mm, impact force %.0f kN (%.0f kN over a load-cell "
                  "interval), support reaction %.0f kN (%.0f kN), %u broken joints, %u yielded bar "
                  "elements and joints, residual %.2e, settling %.1f J",
                  k + 1, r.drop_mass, r.end_time, r.end_reason.c_str(), 1e3 * r.peak_midspan_displacement,
                  1e3 * r.time_of_peak, 1e3 * r.residual_midspan_displacement, 1e-3 * r.peak_impact_force,
                  1e-3 * r.peak_impact_force_load_cell, 1e-3 * r.peak_support_reaction,
                  1e-3 * r.peak_support_reaction_load_cell, r.broken_joints, r.yielded_bars,
                  r.energy_residual, r.settling_energy);
    std::string line = buffer;
    if (r.weight_lifted_at >= 0.0 && r.settling_started_at != r.weight_lifted_at)
      {
        // 'Settling start = rebound': when the beam's first rebound ended (or that it did not)
        if (r.settling_started_at < 0.0)
          line += " (none: the beam's rebound did not end)";
        else
          {
            std::snprintf(buffer, sizeof buffer, " from t = %.4g s, after the rebound", r.settling_started_at);
            line += buffer;
          }
      }
    return line;
  }
} // namespace rc_fdem::app
