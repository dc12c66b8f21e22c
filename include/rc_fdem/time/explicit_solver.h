#pragma once

#include <rc_fdem/bulk/triangle_kernel.h>
#include <rc_fdem/checkpoint/stateful.h>
#include <rc_fdem/energy/energy_ledger.h>
#include <rc_fdem/joints/concrete_joint_group.h>
#include <rc_fdem/joints/elastic_bond_law.h>
#include <rc_fdem/joints/joint_set.h>
#include <rc_fdem/loading/constraint.h>
#include <rc_fdem/time/effect_costs.h>
#include <rc_fdem/time/failure_diagnosis.h>
#include <rc_fdem/time/force_pass.h>

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rc_fdem
{
  /** What the time loop works on; references into a built model. */
  struct SolverParts
  {
    const bulk::TriangleSet                &triangles;
    const joints::JointSet                 &joints;
    joints::ElasticBondLaw                 &bond_law;
    joints::EdgeForceSlots                 &slots;
    NodalState                             &state;
    const std::vector<loading::Constraint> &constraints;
    const std::vector<double>              &reference_x, &reference_y;
    bool                                    damping, gravity;
    double                                  gravity_x, gravity_y;
    // joints of fracturing materials, one group each; none: the elastic bond only
    std::vector<joints::ConcreteJointGroup> *fracture_groups = nullptr;
    // effects that add nodal forces (contact, bars) and their load buffer; none: no loads
    std::vector<ForcePass *> force_passes = {};
    NodalLoads              *loads        = nullptr;
    // the rate of a mass-proportional damping f = -rate m v on the free directions, 1/s,
    // applied inside the triangle pass whenever it is above 0; its owner (an impact
    // sequence's settling) changes it between steps. null: never (no such kernel is made)
    const double *mass_damping_rate = nullptr;
  };

  /**
   * Explicit central-difference time integration with lumped mass. One step is one
   * parallel region with two work-shared loops: the joint pass (bond forces into
   * edge slots) and the fused triangle pass (internal force + slots + gravity, then
   * the update of the triangle's own nodes). Force passes (contact, bars, interlock)
   * read what changed in the fracture groups before the region, then run beside the
   * joint blocks on one thread and leave their forces as nodal loads that the triangle
   * pass adds. Work is split into fixed blocks whose
   * partial sums are added in block order, so every result is identical on any
   * number of threads. The kernel variant (damping, gravity, joints, nodal loads) is chosen once
   * here; the time loop has no test of what the scene contains.
   */
  class ExplicitSolver : public checkpoint::Stateful
  {
  public:
    ExplicitSolver(const SolverParts &parts, double time_step, unsigned int n_threads);

    /** Advances by one step. */
    void
    step();

    /**
     * Advances by one step and returns the energy ledger at the start of the step
     * (positions x(n), velocities v(n) = mean of the half steps).
     */
    energy::EnergyLedger
    step_with_energy();

    /**
     * The energy the mass damping (SolverParts::mass_damping_rate) took in the last step,
     * J (>= 0; 0 if it was off): its force at the step's start through the step's drift.
     */
    double
    mass_damping_work() const
    {
      return last_mass_damping_work;
    }
    /** The kinetic energy of v(n + 1/2) after the last step, J, where the mass damping ran in it. */
    const std::optional<double> &
    kinetic_energy_after_damped_step() const
    {
      return last_kinetic_energy;
    }

    /** Each force pass's terms of the ledger of the last step_with_energy(), in pass order. */
    const std::vector<energy::PassEnergy> &
    pass_energies() const
    {
      return last_pass_energies;
    }

    double
    time() const
    {
      return current_time;
    }
    unsigned long
    n_steps() const
    {
      return steps_done;
    }
    double
    time_step() const
    {
      return dt;
    }
    unsigned int
    n_threads() const
    {
      return threads;
    }

    /**
     * Stored energy of the triangles and elastic-bond joints at the current positions,
     * J (read-only): what an impact sequence books when it moves a drop-weight.
     */
    double
    elastic_energy() const
    {
      double bond = 0.0;
      return stored_energy(bond);
    }

    /**
     * Wall time per effect of the steps done so far by this solver: the triangles, the
     * elastic bond joints, each fracture group, each force pass, the threads' waiting
     * at the barrier (several threads only) and the energy ledger of history steps.
     */
    EffectCosts
    effect_costs() const;

    /** Fastest node, inverted triangles: checked on history steps (read-only). */
    StateExtremes
    state_extremes() const
    {
      return find_state_extremes(parts.triangles, parts.state);
    }

    /** Where a failing run failed: see describe_failure_site(). */
    std::string
    failure_site() const
    {
      return describe_failure_site(parts.triangles, parts.state, parts.reference_x,
                                   parts.reference_y, parts.fracture_groups);
    }

    /**
     * The solver's own state: time, step count and the ledger's sums. Not the nodal
     * state, the fracture groups or the passes (saved by their owners); load() after
     * loading the groups, whose live joint counts set the block counts.
     */
    void
    save(checkpoint::CheckpointWriter &file, const std::string &prefix) const override;
    void
    load(const checkpoint::CheckpointReader &file, const std::string &prefix) override;

  private:
    using TriangleKernel = bulk::StepSums (*)(unsigned int, unsigned int, const bulk::TriangleSet &,
                                              const joints::EdgeForceSlots &, const bulk::StepInput &,
                                              NodalState &);
    static constexpr unsigned int block_size = 512;
    // The concrete joints' blocks, which the threads take until they meet: smaller, so
    // that the last one a thread takes ends nearer to the other's (two chunks of the pass).
    static constexpr unsigned int fracture_block_size = 256;
    // Below this many triangles per thread a step is too short to share: waking the
    // second thread would cost more than it saves. Results do not depend on it.
    static constexpr unsigned int min_triangles_per_thread = 1024;

    void
    advance(bool with_energy = false);
    double
    stored_energy(double &bond_energy) const;
    void
    finish_fracture_passes(bool with_energy);
    void
    clear_loads();
    // the next untaken block of fracture group g, from the front or from the back; no_block: none
    unsigned int
    take_fracture_block(unsigned int g, bool from_front);
    static constexpr unsigned int no_block = ~0u;
    void
    name_effects();

    SolverParts      parts;
    double           dt;
    unsigned int     threads;
    TriangleKernel   kernel;
    TriangleKernel   mass_damped_kernel = nullptr; // the same with the mass damping
    bulk::StepInput  step_input;
    unsigned int     n_triangle_blocks, n_joint_blocks;
    std::vector<bulk::StepSums> block_sums;
    double                last_mass_damping_work = 0.0; // J, of the last step
    std::optional<double> last_kinetic_energy;          // J, after the last step, if damped
    std::vector<const loading::Constraint *> moving_constraints;
    std::vector<double> previous_vx, previous_vy;
    // per fracture group: its per-block results, and its block count (changes as joints break)
    std::vector<std::vector<joints::ConcretePassBlock>> fracture_blocks;
    std::vector<unsigned int> n_fracture_blocks;
    std::vector<std::atomic<std::uint64_t>> fracture_block_range; // per group: untaken blocks, this step
    double fracture_recoverable = 0.0; // of the last energy pass, J
    std::vector<energy::PassEnergy> last_pass_energies;

    // what each effect cost: indices into `costs`, and the clock reads of the parallel
    // region (made by thread 0: its share of each loop, the rest is waiting)
    EffectCosts               costs;
    unsigned int              triangle_cost, elastic_joint_cost = 0, waiting_cost = 0, ledger_cost;
    std::vector<unsigned int> fracture_cost, pass_cost;
    // seconds per thread and effect inside the parallel region (each thread's own share)
    std::vector<double> region_seconds;
    // the force passes run beside the joint blocks, or before the parallel region in a
    // scene without joints; the indices of those that follow the fracture groups
    bool                      passes_beside_joint_blocks = false;
    std::vector<unsigned int> passes_following_fracture;

    double        current_time = 0.0;
    unsigned long steps_done   = 0;
    double        viscous_dissipation = 0.0;
    double        constraint_work     = 0.0; // rectangle sum of dt P over the steps done
    double        first_constraint_power = 0.0, last_constraint_power = 0.0;
    double        initial_energy      = 0.0;
    double        energy_scale        = 0.0;
  };
} // namespace rc_fdem
