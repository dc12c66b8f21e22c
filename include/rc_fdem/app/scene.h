#pragma once

#include <rc_fdem/contact/contact_settings.h>
#include <rc_fdem/app/impact_input.h>
#include <rc_fdem/app/reinforcement_input.h>
#include <rc_fdem/loading/constraint.h>
#include <rc_fdem/material/concrete_fracture.h>
#include <rc_fdem/material/elastic_material.h>
#include <rc_fdem/mesh/body_mesh.h>
#include <rc_fdem/output/probe.h>

#include <deal.II/base/parameter_handler.h>

#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace dealii
{
  class ExceptionBase;
}

namespace rc_fdem::app
{
  /**
   * What a body is for. A support or hold-down is fixed in space (rigid and
   * immobile: its nodes never move, so it adds nothing to dt); a drop-weight is a
   * deformable body whose density is set from its given mass; the others are
   * ordinary deformable bodies. The role also names the body's contact forces.
   */
  enum class BodyRole
  {
    deformable,
    drop_weight,
    impact_plate,
    support,
    hold_down
  };

  /**
   * How a support or hold-down is held: as a rigid block fixed in space, or as an
   * elastic block held at one vertex, so that the beam it bears can rotate on it (pin:
   * held in x and y) and also slide (roller: held in y only), as a test rig's pins,
   * rollers and hold-down yokes let it.
   */
  enum class Bearing
  {
    fixed,
    pin,
    roller
  };

  /** One body: a mesh region with a material, an initial velocity and a role. */
  struct Body
  {
    std::string          name;
    unsigned int         material = 0;
    mesh::BodyMeshSource mesh;
    std::string          initial_velocity = "0; 0"; // muparser expressions of x, y (m/s)
    BodyRole             role = BodyRole::deformable;
    double               mass = 0.0; // kg; 0: from the material's density
    Bearing              bearing = Bearing::fixed; // supports and hold-downs only
    dealii::Point<2>     bearing_point;            // m; the vertex held by a pin or roller

    bool
    supports() const
    {
      return role == BodyRole::support || role == BodyRole::hold_down;
    }

    /** Rigid and immobile: a support or hold-down with a fixed bearing. */
    bool
    fixed() const
    {
      return supports() && bearing == Bearing::fixed;
    }
  };

  /** How long and how finely to integrate. */
  struct TimeControl
  {
    double end_time              = 1e-3; // s
    double time_step             = 0.0;  // s; 0: safety factor x dt_critical
    double safety_factor         = 0.5;
    double energy_residual_bound = 0.01; // relative to the largest energy of the run
  };

  /** What is written, where and how often. */
  struct OutputControl
  {
    std::string directory;                // default output/<scene name>
    double      vtu_interval     = 0.0;   // s; 0: first and last state only
    double      history_interval = 0.0;   // s; 0: every 100 steps
    double      checkpoint_interval = 0.0; // s; 0: a checkpoint at the end (and on a stop) only
    bool        crack_pictures   = true;  // scripts/crack_pictures.py at the end of a finished run
  };

  /**
   * Everything a scene file says, checked. Every part declares its own subsection,
   * each entry bound to the member that holds its value (the member's initializer is
   * the default), and then checks what it holds; the lists of bodies, materials,
   * constraints and probes are read first, then a subsection is declared for each
   * name (one object per name) and the file is read again, strictly: an unknown entry,
   * a wrong type or a value out of range is an error naming the file, the line and the
   * entry.
   */
  struct Scene
  {
    std::string file;      // as given
    std::string directory; // the file's folder, for relative paths
    std::string name;

    material::PlaneModel plane     = material::PlaneModel::plane_stress;
    double               thickness = 1.0; // m
    bool                 gravity   = false;
    double               gravity_x = 0.0, gravity_y = -9.81; // m/s^2
    double               max_triangles = 2e6; // cap on the triangle count, checked before meshing
    bool                 allow_implausible_values = false; // 'Model/Allow implausible values'
    // 'Model/Allow implausible values': the values outside their ranges it let through
    std::vector<std::string> implausible_values_allowed;

    std::vector<material::ElasticMaterial> materials;
    std::vector<material::ConcreteFracture> fracture; // per material, same order
    std::vector<Body>                      bodies;
    std::vector<loading::Constraint>       constraints;
    std::vector<output::Probe>             probes;
    contact::ContactSettings               contact;
    ReinforcementInput                     reinforcement; // bars and steels; empty: none
    TimeControl                            time;
    OutputControl                          output;
    ImpactSequenceInput                    impacts; // no stages: one run to 'Time/End time'
    // every entry ('Section/Name', value) as parsed: the scene's hash in a checkpoint
    std::vector<std::pair<std::string, std::string>> entries;
  };

  /** Reads and checks a scene; throws InputError. */
  Scene
  read_scene(const std::string &file);

  /** Every entry a scene may have, with documentation, units and defaults. */
  void
  print_parameters(std::ostream &out);
  /** deal.II's message of `e` on one line, without its header of source files and lines. */
  std::string
  deal_ii_message(const dealii::ExceptionBase &e);
} // namespace rc_fdem::app
