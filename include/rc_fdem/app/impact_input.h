#pragma once

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace rc_fdem::app
{
  /** How a stage brings the beam to rest once the weight is lifted (loading/settling_damping.h). */
  enum class SettlingMethod
  {
    viscous, // mass-proportional damping 'Settling damping'
    kinetic  // kinetic damping: the velocities taken to zero at each kinetic-energy peak
  };

  /** When the settling starts. */
  enum class SettlingStart
  {
    lift,   // as the drop-weight is lifted away
    rebound // at the top of the beam's first (or n-th) rebound after the lift
  };

  /**
   * One impact of a sequence ('subsection Impact <k>'): the drop-weight, its speed and
   * starting gap, and how the stage ends (doc/impact_sequences.md).
   */
  struct ImpactStageInput
  {
    double mass  = 0.0;   // kg
    double speed = 0.0;   // m/s, downward
    double gap   = 1e-3;  // m, between the weight's bottom and the plate's top
    // the stage ends at whichever comes first; 0: that criterion is off
    double maximum_duration      = 0.0; // s
    double rest_kinetic_energy   = 0.0; // J, of the whole model
    double rest_midspan_velocity = 0.0; // m/s, |v| of the midspan probe's nodes
    double rest_time             = 0.0; // s the two must hold
    SettlingMethod settling_method = SettlingMethod::viscous;
    double settling_damping      = 0.0; // 1/s, mass-proportional (viscous), once the weight is lifted away
    SettlingStart settling_start = SettlingStart::lift;
    unsigned int  rebounds_before_settling = 1; // tops of free rebounds, with SettlingStart::rebound

    /** Tops of the beam's free rebounds the settling waits for (0: it starts at the lift). */
    unsigned int
    settling_rebounds() const
    {
      return settling_start == SettlingStart::rebound ? rebounds_before_settling : 0;
    }

    bool
    ends_at_rest() const
    {
      return rest_time > 0.0;
    }
  };

  /** The sequence: its stages and what they share ('subsection Impact sequence'). */
  struct ImpactSequenceInput
  {
    std::vector<ImpactStageInput> stages; // empty: a single run to 'Time/End time'
    std::string                   midspan_probe; // a displacement probe's name
    unsigned int                  probe = 0;     // its index in Scene::probes
    double                        removal_lift = 1.0; // m the rebounded weight is lifted by
    unsigned int                  drop_weight = 0, plate = 0; // body indices
  };

  /** The names k of the subsections 'Impact <k>' the file opens, checked to be 1, 2, ... */
  unsigned int
  count_impact_subsections(const std::vector<std::string> &top_level_subsections,
                           const std::string &file);

  /**
   * Declares 'Impact sequence' and 'Impact 1' ... 'Impact <n>' (n = 0: the generic one,
   * for the listing), bound to `in` and to one stage of it per impact (sized here; `in`
   * must keep them where they are until the file is parsed).
   */
  void
  declare_impact_sections(dealii::ParameterHandler &prm, unsigned int n_impacts,
                          ImpactSequenceInput &in);

  /**
   * Checks the values read; throws InputError naming the file, the entry and the problem
   * (missing mass, a speed that is not positive, a gap that is not positive, a stage
   * without an end). Bodies and probes are checked by resolve_impact_parts().
   */
  void
  check_impact_sections(ImpactSequenceInput &in, unsigned int n_impacts, const std::string &file);

  struct Scene;
  /**
   * Finds the drop-weight, the impact plate and the midspan probe of a scene with
   * impacts, and gives the drop-weight body the lightest mass of the sequence (the
   * model, and dt, are built with it; a heavier weight only lowers its wave speed).
   */
  void
  resolve_impact_parts(Scene &scene);
} // namespace rc_fdem::app
