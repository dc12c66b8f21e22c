#include <rc_fdem/joints/joint_kernel.h>
#include <rc_fdem/time/explicit_solver.h>

#include <omp.h>

#include <algorithm>

namespace rc_fdem
{
  namespace
  {
    using Kernel = bulk::StepSums (*)(unsigned int, unsigned int, const bulk::TriangleSet &,
                                      const joints::EdgeForceSlots &, const bulk::StepInput &, NodalState &);

    // The kernel instance for what the scene contains, chosen once.
    template <bool... chosen>
    Kernel
    select_kernel()
    {
      return &bulk::advance_triangles<chosen...>;
    }
    template <bool... chosen, typename... Rest>
    Kernel
    select_kernel(const bool next, const Rest... rest)
    {
      return next ? select_kernel<chosen..., true>(rest...) : select_kernel<chosen..., false>(rest...);
    }

    unsigned int
    n_blocks(const unsigned int n, const unsigned int block)
    {
      return (n + block - 1) / block;
    }
  } // namespace

  ExplicitSolver::ExplicitSolver(const SolverParts &parts, const double time_step,
                                 const unsigned int n_threads)
    : parts(parts)
    , dt(time_step)
    , threads(std::max(1u, std::min(n_threads, parts.triangles.n_triangles / min_triangles_per_thread)))
    , step_input{time_step, parts.gravity_x, parts.gravity_y}
  {
    bool with_joints = parts.joints.n_joints > 0;
    if (parts.fracture_groups)
      for (const auto &g : *parts.fracture_groups)
        {
          with_joints = with_joints || g.joints.n_joints > 0;
          n_fracture_blocks.push_back(n_blocks(g.joints.n_joints, fracture_block_size));
          fracture_blocks.emplace_back(n_fracture_blocks.back());
        }
    fracture_block_range = std::vector<std::atomic<std::uint64_t>>(n_fracture_blocks.size());
    if (parts.fracture_groups)
      for (ForcePass *pass : parts.force_passes)
        pass->attach_fracture_groups(*parts.fracture_groups);
    const bool with_loads = !parts.force_passes.empty();
    kernel = select_kernel(parts.damping, parts.gravity, with_joints, with_loads, false);
    if (parts.mass_damping_rate)
      mass_damped_kernel = select_kernel(parts.damping, parts.gravity, with_joints, with_loads, true);
    if (with_loads)
      step_input.load_x = parts.loads->fx.data(), step_input.load_y = parts.loads->fy.data();
    n_triangle_blocks = n_blocks(parts.triangles.n_triangles, block_size);
    n_joint_blocks    = n_blocks(parts.joints.n_joints, block_size);
    block_sums.assign(n_triangle_blocks, bulk::StepSums{});
    for (const auto &c : parts.constraints)
      if (c.moves())
        moving_constraints.push_back(&c);
    name_effects();


    double bond;
    const double stored = stored_energy(bond);
    double kinetic = 0.0;
    for (unsigned int i = 0; i < parts.state.n_nodes(); ++i)
      kinetic += 0.5 * parts.state.mass[i] *
                 (parts.state.vx[i] * parts.state.vx[i] + parts.state.vy[i] * parts.state.vy[i]);
    initial_energy = stored + kinetic;
  }

  void
  ExplicitSolver::name_effects()
  {
    std::string triangles = "triangles (elastic";
    triangles += parts.damping ? ", viscous damping" : "";
    triangles += parts.gravity ? ", gravity" : "";
    triangles += parts.mass_damping_rate ? ", settling damping" : "";
    triangle_cost = costs.add(triangles + ")");
    if (parts.joints.n_joints > 0)
      elastic_joint_cost = costs.add("elastic bond joints");
    if (parts.fracture_groups)
      for (const auto &g : *parts.fracture_groups)
        {
          std::string name = "fracture of " + g.material_name;
          name += g.shear_softening ? " (tension and shear" : " (tension";
          name += g.strain_rate_effect ? ", rate effect)" : ")";
          fracture_cost.push_back(costs.add(name));
        }
    // Passes run beside the joint blocks, on the thread that takes them, where there
    // are joint blocks to share the time with; otherwise before the region, where they
    // may use the threads themselves.
    passes_beside_joint_blocks = n_joint_blocks > 0 || !n_fracture_blocks.empty();
    for (unsigned int p = 0; p < parts.force_passes.size(); ++p)
      {
        pass_cost.push_back(costs.add(parts.force_passes[p]->effect_name()));
        if (parts.force_passes[p]->follows_fracture())
          passes_following_fracture.push_back(p);
      }
    if (threads > 1)
      waiting_cost = costs.add("threads waiting (load imbalance)");
    ledger_cost = costs.add("energy ledger (history steps)");
    region_seconds.assign(threads * costs.names().size(), 0.0);
  }

  EffectCosts
  ExplicitSolver::effect_costs() const
  {
    // the region's charges: the mean over the threads of each one's share
    EffectCosts  all      = costs;
    const auto   n        = costs.names().size();
    for (unsigned int t = 0; t < threads; ++t)
      for (unsigned int e = 0; e < n; ++e)
        all.charge(e, region_seconds[t * n + e] / threads);
    return all;
  }

  void
  ExplicitSolver::advance(const bool with_energy)
  {
    using Clock = EffectCosts::Clock;
    const unsigned int n_tri = parts.triangles.n_triangles;
    const unsigned int n_jnt = parts.joints.n_joints;
    const unsigned int n_groups = fracture_blocks.size();
    auto clock = Clock::now();
    // what the passes read of the fracture groups, before the joint pass writes them
    for (const unsigned int p : passes_following_fracture)
      {
        parts.force_passes[p]->follow_fracture(parts.state);
        clock = costs.charge_since(pass_cost[p], clock);
      }
    if (!passes_beside_joint_blocks)
      {
        clear_loads();
        for (unsigned int p = 0; p < parts.force_passes.size(); ++p)
          {
            parts.force_passes[p]->add_forces(parts.state, *parts.loads, current_time, dt, with_energy);
            clock = costs.charge_since(pass_cost[p], clock);
          }
      }
    // the scene's velocities are v(0): the first kick is half a step
    step_input.kick_fraction = steps_done == 0 ? 0.5 : 1.0;
    // the mass damping of this step, as its owner set it between steps
    step_input.mass_damping_rate = parts.mass_damping_rate ? *parts.mass_damping_rate : 0.0;
    const TriangleKernel step_kernel = step_input.mass_damping_rate > 0.0 ? mass_damped_kernel : kernel;
    const unsigned int n_effects = costs.names().size();
    for (unsigned int g = 0; g < n_groups; ++g)
      fracture_block_range[g].store(n_fracture_blocks[g], std::memory_order_relaxed); // [0, n)
    // every thread's clock starts where the region does: a thread's start-up goes to
    // its first charge, and the threads' shares add up to the region's wall time
    const auto        region_start = Clock::now();
    Clock::time_point master_done; // thread 0's last charge: the join is charged from there
#pragma omp parallel num_threads(threads)
    {
      double *const seconds = region_seconds.data() + omp_get_thread_num() * n_effects;
      auto          tick    = region_start;
      const auto    charge  = [&](const unsigned int effect) {
        const auto now = Clock::now();
        seconds[effect] += std::chrono::duration<double>(now - tick).count();
        tick = now;
      };
      // The force passes (contact, bars, interlock, settling) run on thread 0, in
      // their order, while the others take joint blocks. Every block writes its own
      // slots and result, summed in block order: the same bits whoever runs which block.
      const bool first_thread = omp_get_thread_num() == 0;
      if (passes_beside_joint_blocks && first_thread && !parts.force_passes.empty())
        clear_loads(), charge(pass_cost[0]); // (the clearing is charged to the first pass)
      if (passes_beside_joint_blocks && first_thread)
        for (unsigned int p = 0; p < parts.force_passes.size(); ++p)
          {
            parts.force_passes[p]->add_forces(parts.state, *parts.loads, current_time, dt, with_energy);
            charge(pass_cost[p]);
          }
#pragma omp for schedule(dynamic, 1) nowait
      for (unsigned int b = 0; b < n_joint_blocks; ++b)
        joints::compute_joint_forces(b * block_size, std::min(n_jnt, (b + 1) * block_size),
                                     parts.joints, parts.bond_law, parts.state, parts.slots);
      if (n_jnt > 0)
        charge(elastic_joint_cost);
      // Concrete joints write their own slots, so they need no barrier after the
      // elastic ones; the triangle pass below waits for both.
      for (unsigned int g = 0; g < n_groups; ++g)
        {
          auto &group = (*parts.fracture_groups)[g];
          const joints::ConcretePass pass = with_energy ? group.pass_with_energy : group.pass;
          const unsigned int n = group.joints.n_joints;
          // Thread 0 takes the group's blocks from the front once its passes are done,
          // the others from the back, until they meet: each thread works on nearly the
          // same joints every step, mostly near the triangles of its static share below
          // (joints follow the mesh's vertex numbering, triangles its element numbering,
          // both spatially coherent in a Gmsh mesh), so their positions and slots stay in
          // its own cache; with dynamic blocks the pass cost two threads 1.8 times the
          // CPU time of one (doc/performance.md).
          for (unsigned int b; (b = take_fracture_block(g, first_thread)) != no_block;)
            fracture_blocks[g][b] = pass(b * fracture_block_size, std::min(n, (b + 1) * fracture_block_size), group,
                                         parts.state, parts.slots, dt);
          charge(fracture_cost[g]);
        }
#pragma omp barrier
      charge(threads > 1 ? waiting_cost : triangle_cost);
#pragma omp for schedule(static)
      for (unsigned int b = 0; b < n_triangle_blocks; ++b)
        block_sums[b] = step_kernel(b * block_size, std::min(n_tri, (b + 1) * block_size),
                                        parts.triangles, parts.slots, step_input, parts.state);
      charge(triangle_cost);
      if (omp_get_thread_num() == 0)
        master_done = tick;
    }
    costs.charge_since(triangle_cost, master_done);
    if (n_groups > 0)
      finish_fracture_passes(with_energy);
    clock = Clock::now(); // the step's sums below belong to the triangles' update
    if (parts.damping)
      {
        double power = 0.0;
        for (const auto &sums : block_sums)
          power += sums.viscous_power;
        // the kick of the first step is half a step long
        viscous_dissipation += step_input.kick_fraction * dt * power;
      }
    if (step_input.mass_damping_rate > 0.0)
      {
        double power = 0.0, kinetic = 0.0;
        for (const auto &sums : block_sums)
          power += sums.mass_damping_power, kinetic += sums.kinetic_energy;
        last_mass_damping_work = -dt * power;
        last_kinetic_energy    = kinetic;
      }
    else
      last_mass_damping_work = 0.0, last_kinetic_energy.reset();
    // Moving supports deliver the power R . v with the reaction R = -f of the step.
    if (!moving_constraints.empty())
      {
        double power = 0.0;
        for (const auto *c : moving_constraints)
          {
            double rx, ry;
            c->reaction(parts.state, rx, ry);
            power += (c->constrain_x ? rx * c->velocity_x : 0.0) +
                     (c->constrain_y ? ry * c->velocity_y : 0.0);
          }
        if (steps_done == 0)
          first_constraint_power = power;
        last_constraint_power = power;
        constraint_work += dt * power;
      }
    current_time += dt;
    ++steps_done;
    costs.charge_since(triangle_cost, clock);
  }

  void
  ExplicitSolver::clear_loads()
  {
    // On the thread that adds the loads: the triangle pass on the other cores only reads
    // them, so a load line crosses between the cores once per step, not twice.
    if (parts.force_passes.empty())
      return;
    std::fill(parts.loads->fx.begin(), parts.loads->fx.end(), 0.0);
    std::fill(parts.loads->fy.begin(), parts.loads->fy.end(), 0.0);
  }

  unsigned int
  ExplicitSolver::take_fracture_block(const unsigned int g, const bool from_front)
  {
    // the untaken blocks [front, back) of group g, packed as front << 32 | back
    std::atomic<std::uint64_t> &range = fracture_block_range[g];
    std::uint64_t               now   = range.load(std::memory_order_relaxed);
    for (;;)
      {
        const std::uint64_t front = now >> 32, back = now & 0xffffffffu;
        if (front >= back)
          return no_block;
        const std::uint64_t next = from_front ? ((front + 1) << 32 | back) : (front << 32 | (back - 1));
        if (range.compare_exchange_weak(now, next, std::memory_order_relaxed))
          return from_front ? front : back - 1;
      }
  }

  void
  ExplicitSolver::finish_fracture_passes(const bool with_energy)
  {
    // Block results in block order: the same sums on any number of threads.
    if (with_energy)
      fracture_recoverable = 0.0;
    auto clock = EffectCosts::Clock::now();
    for (unsigned int g = 0; g < fracture_blocks.size(); ++g)
      {
        auto        &group    = (*parts.fracture_groups)[g];
        unsigned int n_broken = 0;
        for (unsigned int b = 0; b < n_fracture_blocks[g]; ++b)
          {
            const auto &r = fracture_blocks[g][b];
            group.work += r.work;
            if (with_energy)
              fracture_recoverable += r.recoverable;
            n_broken += r.n_broken;
          }
        if (n_broken > 0)
          {
            // The positions are x(n+1) now; the joint broke at the pass of x(n).
            joints::remove_broken_joints(group, parts.slots, parts.state, current_time, steps_done);
            n_fracture_blocks[g] = n_blocks(group.joints.n_joints, fracture_block_size);
          }
        clock = costs.charge_since(fracture_cost[g], clock);
      }
  }

  void
  ExplicitSolver::step()
  {
    advance();
  }

  double
  ExplicitSolver::stored_energy(double &bond_energy) const
  {
    // Fixed blocks summed in order: the same total on any number of threads.
    std::vector<double> strain(n_triangle_blocks), bond(n_joint_blocks);
    const unsigned int  n_tri = parts.triangles.n_triangles, n_jnt = parts.joints.n_joints;
#pragma omp parallel num_threads(threads)
    {
#pragma omp for schedule(static)
      for (unsigned int b = 0; b < n_triangle_blocks; ++b)
        strain[b] = bulk::strain_energy(b * block_size, std::min(n_tri, (b + 1) * block_size),
                                        parts.triangles, parts.state);
#pragma omp for schedule(static)
      for (unsigned int b = 0; b < n_joint_blocks; ++b)
        bond[b] = joints::joint_stored_energy(b * block_size, std::min(n_jnt, (b + 1) * block_size),
                                              parts.joints, parts.bond_law, parts.state);
    }
    double total_strain = 0.0;
    bond_energy         = 0.0;
    for (const double s : strain)
      total_strain += s;
    for (const double s : bond)
      bond_energy += s;
    return total_strain + bond_energy;
  }

  energy::EnergyLedger
  ExplicitSolver::step_with_energy()
  {
    auto clock = EffectCosts::Clock::now();
    const NodalState &s = parts.state;
    energy::EnergyLedger ledger;
    ledger.time        = current_time;
    ledger.initial     = initial_energy;
    const double stored = stored_energy(ledger.bond);
    ledger.strain      = stored - ledger.bond;
    double gravity_work = 0.0;
    if (parts.gravity)
      for (unsigned int i = 0; i < s.n_nodes(); ++i)
        gravity_work += s.mass[i] * (parts.gravity_x * (s.x[i] - parts.reference_x[i]) +
                                     parts.gravity_y * (s.y[i] - parts.reference_y[i]));
    const double viscous_before = viscous_dissipation; // of the steps before this one
    previous_vx = s.vx;
    previous_vy = s.vy;
    costs.charge_since(ledger_cost, clock);
    advance(true);
    clock = EffectCosts::Clock::now();
    // The kinetic energy below is at v(n), half a kick past v(n - 1/2): half the viscous work of
    // this step's kick belongs to it (without it the residual is dt P_visc / 2, first order in
    // dt; doc/verification_stability.md 6). At n = 0 the kinetic energy is v(0)'s: none.
    ledger.viscous = steps_done == 1 ? viscous_before : 0.5 * (viscous_before + viscous_dissipation);
    if (!fracture_blocks.empty())
      {
        // the concrete pass of this step evaluated x(n): its recoverable energy and
        // the work done on the joints up to x(n)
        double work = 0.0;
        for (const auto &g : *parts.fracture_groups)
          work += g.work;
        ledger.bond += fracture_recoverable;
        ledger.fracture = work - fracture_recoverable;
      }
    // Work of moving supports up to x(n) by the trapezoidal rule over the step
    // powers P(0) ... P(n): the rectangle sum to step n - 1 plus (P(n) - P(0)) / 2.
    // (The plain sum leaves an O(dt) offset after an impulsive start.)
    const double supports_work =
      constraint_work - dt * last_constraint_power + 0.5 * dt * (last_constraint_power - first_constraint_power);
    ledger.external_work = supports_work + gravity_work;
    last_pass_energies.resize(parts.force_passes.size());
    for (unsigned int p = 0; p < parts.force_passes.size(); ++p)
      {
        const ForcePass &pass = *parts.force_passes[p];
        auto            &term = last_pass_energies[p];
        if (term.effect.empty())
          term.effect = pass.effect_name();
        term.stored = pass.stored_energy(), term.dissipated = pass.dissipated_energy();
        ledger.other_stored += term.stored;
        ledger.other_dissipated += term.dissipated;
      }
    // v(n) = (v(n - 1/2) + v(n + 1/2)) / 2; at n = 0 the start value itself
    const double weight_before = steps_done == 1 ? 1.0 : 0.5;
    double       kinetic       = 0.0;
    for (unsigned int i = 0; i < s.n_nodes(); ++i)
      {
        const double vx = weight_before * previous_vx[i] + (1.0 - weight_before) * s.vx[i];
        const double vy = weight_before * previous_vy[i] + (1.0 - weight_before) * s.vy[i];
        kinetic += 0.5 * s.mass[i] * (vx * vx + vy * vy);
      }
    ledger.kinetic = kinetic;
    ledger.scale   = energy_scale;
    ledger.update_scale();
    energy_scale = ledger.scale;
    costs.charge_since(ledger_cost, clock);
    return ledger;
  }
  void
  ExplicitSolver::save(checkpoint::CheckpointWriter &file, const std::string &prefix) const
  {
    checkpoint::Scope out(file, prefix);
    out.write("time", current_time);
    out.write("steps", steps_done);
    out.write("sums", std::vector<double>{viscous_dissipation, constraint_work, first_constraint_power,
                                          last_constraint_power, initial_energy, energy_scale,
                                          fracture_recoverable});
  }

  void
  ExplicitSolver::load(const checkpoint::CheckpointReader &file, const std::string &prefix)
  {
    const checkpoint::Scope in(file, prefix);
    in.get("time", current_time);
    in.get("steps", steps_done);
    std::vector<double> sums;
    in.read_sized("sums", sums, 7);
    viscous_dissipation = sums[0], constraint_work = sums[1], first_constraint_power = sums[2];
    last_constraint_power = sums[3], initial_energy = sums[4], energy_scale = sums[5];
    fracture_recoverable = sums[6];
    for (unsigned int g = 0; g < n_fracture_blocks.size(); ++g)
      n_fracture_blocks[g] = n_blocks((*parts.fracture_groups)[g].joints.n_joints, fracture_block_size);
  }
} // namespace rc_fdem
