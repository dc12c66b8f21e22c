#pragma once

#include <rc_fdem/checkpoint/stateful.h>
#include <rc_fdem/time/nodal_state.h>

#include <string>
#include <utility>
#include <vector>

namespace rc_fdem
{
  namespace joints
  {
    struct ConcreteJointGroup;
  }

  /**
   * Forces that effects other than triangles and joints put on nodes (contact,
   * reinforcement), gathered before the triangle pass. The fused triangle kernel adds
   * them to its nodes and clears them, so a pass only ever adds to the nodes it
   * touches. A scene without such effects has no loads and runs a kernel without
   * their instructions.
   */
  struct NodalLoads
  {
    std::vector<double> fx, fy; // N, per node, vertex-major like NodalState

    void
    resize(const unsigned int n_nodes)
    {
      fx.assign(n_nodes, 0.0), fy.assign(n_nodes, 0.0);
    }
  };

  /**
   * One effect that adds nodal forces once per step. Called once per step, never per
   * element: the virtual call costs nothing next to the work inside. Forces are
   * evaluated at the positions x(n) and half-step velocities v(n - 1/2) the step
   * starts from. Its state (springs, histories, counters) is saved and loaded through
   * checkpoint::Stateful.
   */
  class ForcePass : public checkpoint::Stateful
  {
  public:
    virtual ~ForcePass() = default;

    /** Adds the forces at x(n) to `loads`; with_energy: also evaluate stored_energy(). */
    virtual void
    add_forces(const NodalState &state, NodalLoads &loads, double time, double dt,
               bool with_energy) = 0;

    /** Recoverable energy at x(n) of the last add_forces(..., true), J. */
    virtual double
    stored_energy() const = 0;

    /** Energy dissipated up to x(n) of the last add_forces(..., true), J. */
    virtual double
    dissipated_energy() const = 0;

    /**
     * The part of a step that reads the fracture groups (joints broken in the last
     * step, damage), which the joint pass writes: called once per step before the
     * step's parallel region, at x(n), for the passes whose follows_fracture() is
     * true. add_forces() then runs beside the joint blocks, so it must read only the
     * nodal state and the pass's own data. None by default.
     */
    virtual void
    follow_fracture(const NodalState &state)
    {
      (void)state;
    }

    /** Whether follow_fracture() does anything (the solver calls only those that do). */
    virtual bool
    follows_fracture() const
    {
      return false;
    }

    /**
     * For a pass that integrates nodes of its own (the bonded bars): sets them at rest,
     * half a drift back from x(n + 1), as the kinetic settling does with the solver's
     * nodes at the same moment; returns the kinetic energy of v(n + 1/2) it took, J.
     * Nothing by default.
     */
    virtual double
    stop_own_nodes(const double dt)
    {
      (void)dt;
      return 0.0;
    }

    /** The effect's name in the run's cost table (summary.json "effects"). */
    virtual std::string
    effect_name() const = 0;

    /** Names of the history.csv columns this effect writes (energies, forces, probes). */
    virtual void
    history_names(std::vector<std::string> &names) const = 0;

    /** Their values after the last add_forces(..., true), in the same order. */
    virtual void
    history_values(std::vector<double> &values) const = 0;

    /** One line for the end-of-run report (counts, what it did); empty by default. */
    virtual std::string
    report() const
    {
      return {};
    }

    /**
     * The fracture groups of the run, given by the solver that runs the pass (so that
     * a pass never holds a pointer into a model that moved, or into groups added after
     * the model was built). A pass that reads broken joints keeps the reference; it is
     * valid while that solver lives. Called once per solver; ignored by default.
     */
    virtual void
    attach_fracture_groups(std::vector<joints::ConcreteJointGroup> &groups)
    {
      (void)groups;
    }

    /** Per-triangle fields for the VTU output (name, one value per triangle); none by default. */
    virtual void
    cell_fields(std::vector<std::pair<std::string, std::vector<double>>> &fields) const
    {
      (void)fields;
    }
  };
} // namespace rc_fdem
