#pragma once

#include <rc_fdem/app/model.h>
#include <rc_fdem/app/scene.h>
#include <rc_fdem/time/critical_time_step.h>
#include <rc_fdem/time/force_pass.h>

#include <deal.II/base/parameter_handler.h>

#include <memory>
#include <vector>

namespace rc_fdem::app
{
  /** What the force passes add to the stiffness that bounds the time step. */
  struct ForcePassStiffness
  {
    std::vector<RankOneStiffness> rank_one; // e.g. the bars' elements and joints
    std::vector<double>           per_node; // N/m per node (e.g. contact); empty: none
  };

  /**
   * Builds one effect that adds nodal forces, in two phases: before dt_critical, once
   * the mesh, triangles and joints exist (its stiffness for the bound), and after the
   * fracture groups exist (the pass itself).
   */
  class ForcePassBuilder
  {
  public:
    virtual ~ForcePassBuilder() = default;

    /** Adds the effect's stiffness for dt_critical; none by default. */
    virtual void
    add_stiffness(ForcePassStiffness &stiffness)
    {
      (void)stiffness;
    }

    /** The pass, once the model's fracture groups exist (it may note itself in `model`). */
    virtual std::unique_ptr<ForcePass>
    build(Model &model) = 0;
  };

  /**
   * One row of the table of force-pass effects: its name and how a scene asks for it.
   * plan() returns nullptr when the scene does not ask for the effect, which then is not
   * built and costs nothing. Throws InputError for what the scene got wrong.
   *
   * An effect with global entries of its own (contact: the 'Contact' subsection) declares
   * them here too: declare_entries() declares its subsection at the top level of a scene,
   * each entry bound to its place in `scene`, and check_entries() checks them once the
   * file is read (InputError). Entries that belong to another section stay there
   * (interlock's switch is a material entry, the bars have their own subsections).
   */
  struct ForcePassEffect
  {
    const char *name;
    std::unique_ptr<ForcePassBuilder> (*plan)(const Scene &scene, const Model &model, unsigned int n_threads);
    void (*declare_entries)(dealii::ParameterHandler &prm, Scene &scene) = nullptr;
    void (*check_entries)(Scene &scene)                                  = nullptr;
  };

  /**
   * The force-pass effects, in the order their forces are added to the nodal loads
   * (contact, aggregate interlock, bars; the order fixes the sums' last bits, and with
   * them the run's). An impact sequence's settling damping follows them. A new effect
   * is its own files (its pass, its builder, its settings) and one row here; global
   * entries of its own also need their member in Scene.
   */
  const std::vector<ForcePassEffect> &
  force_pass_effects();
} // namespace rc_fdem::app
