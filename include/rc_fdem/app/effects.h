#pragma once

#include <rc_fdem/app/model.h>
#include <rc_fdem/app/scene.h>
#include <rc_fdem/time/critical_time_step.h>
#include <rc_fdem/time/force_pass.h>

#include <deal.II/base/parameter_handler.h>

#include <memory>
#include <string>
#include <vector>

namespace rc_fdem::app
{
  /** What the effects add to the stiffness that bounds the time step. */
  struct EffectStiffness
  {
    std::vector<RankOneStiffness> rank_one; // e.g. the bars' elements and joints
    std::vector<double>           per_node; // N/m per node (e.g. contact); empty: none
  };

  /**
   * Builds one effect of a scene, in three phases around dt_critical, which every
   * effect may change: prepare() sets the model's fixed data that the effect changes
   * and the bound reads (the triangles' viscosities), add_stiffness() adds the springs
   * the effect puts between nodes, and build(), once dt_critical is known, makes the
   * effect's state. An effect that adds nodal forces returns its force pass; one that
   * the solver runs inside its own passes (the damped or gravity variant of the
   * triangle kernel, the fracture groups beside the joint blocks) sets its part of the
   * model and returns nullptr.
   */
  class EffectBuilder
  {
  public:
    virtual ~EffectBuilder() = default;

    /** Sets the model's data that the effect changes, before dt_critical; none by default. */
    virtual void
    prepare(Model &model)
    {
      (void)model;
    }

    /** Adds the effect's stiffness for dt_critical; none by default. */
    virtual void
    add_stiffness(EffectStiffness &stiffness)
    {
      (void)stiffness;
    }

    /** After dt_critical: the effect's force pass (it may note itself in `model`), or nullptr. */
    virtual std::unique_ptr<ForcePass>
    build(Model &model) = 0;
  };

  /**
   * One row of the table of effects: its name, how a scene asks for it and how the
   * run's report states it. plan() returns nullptr when the scene does not ask for the
   * effect, which then is not built and costs nothing; it throws InputError for what
   * the scene got wrong. describe() gives the report's lines for the effect, each
   * ending in a newline, or nothing when the scene does not ask for it.
   *
   * An effect with global entries of its own (contact: the 'Contact' subsection) declares
   * them here too: declare_entries() declares its subsection at the top level of a scene,
   * each entry bound to its place in `scene`, and check_entries() checks them once the
   * file is read (InputError). Entries that belong to another section stay there (the
   * damping, fracture and interlock entries are a material's, the bars have their own
   * subsections).
   */
  struct Effect
  {
    const char *name;
    std::unique_ptr<EffectBuilder> (*plan)(const Scene &scene, const Model &model, unsigned int n_threads);
    std::string (*describe)(const Scene &scene, const Model &model);
    void (*declare_entries)(dealii::ParameterHandler &prm, Scene &scene) = nullptr;
    void (*check_entries)(Scene &scene)                                  = nullptr;
  };

  /**
   * Every effect beyond the elastic triangles, in the order they are built and
   * reported: viscous damping, gravity, fracture, then those that add nodal forces in
   * the order their forces are added to the loads (contact, aggregate interlock, bars;
   * the order fixes the sums' last bits, and with them the run's). An impact sequence's
   * settling damping follows them. A new effect is its own files (its pass or its part
   * of the model, its builder, its settings) and one row here; global entries of its own
   * also need their member in Scene.
   */
  const std::vector<Effect> &
  effects();
} // namespace rc_fdem::app
