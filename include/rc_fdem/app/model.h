#pragma once

#include <rc_fdem/app/scene.h>
#include <rc_fdem/bulk/triangle_set.h>
#include <rc_fdem/joints/concrete_joint_group.h>
#include <rc_fdem/joints/edge_force_slots.h>
#include <rc_fdem/joints/elastic_bond_law.h>
#include <rc_fdem/joints/joint_set.h>
#include <rc_fdem/loading/constraint.h>
#include <rc_fdem/mesh/discrete_mesh.h>
#include <rc_fdem/output/probe.h>
#include <rc_fdem/rebar/bonded_bar_pass.h>
#include <rc_fdem/rebar/rebar_pass.h>
#include <rc_fdem/time/critical_time_step.h>
#include <rc_fdem/time/force_pass.h>
#include <rc_fdem/time/nodal_state.h>

#include <memory>
#include <vector>

namespace rc_fdem::contact
{
  class ContactPass;
}

namespace rc_fdem::app
{
  /**
   * Everything the time loop works on, built once from a scene: the discrete mesh,
   * the fixed data of triangles and joints, the nodal state with constraints and
   * initial velocities applied, the probes, and the stable time step.
   */
  struct Model
  {
    mesh::TriangleSoup     soup;
    mesh::DiscreteMesh     mesh;
    bulk::TriangleSet      triangles;
    joints::JointSet       joints;   // elastic-bond joints
    joints::ElasticBondLaw bond_law;
    std::vector<joints::ConcreteJointGroup> fracture_groups; // one per fracturing material
    joints::EdgeForceSlots slots;
    NodalState             state;
    std::vector<loading::Constraint> constraints;
    std::vector<output::Probe>       probes;
    // effects that add nodal forces, in the order of effects() (the order
    // their loads are summed in); empty: none run
    std::vector<std::unique_ptr<ForcePass>> force_passes;
    NodalLoads                              loads; // sized only when there are passes
    rebar::RebarPass *rebar = nullptr; // the bars' pass among force_passes, for output; none: nullptr
    rebar::BondedBarPass *bonded_bars = nullptr; // the bars with own nodes ('Bond model = bond-slip'), the same
    // the contact pass among force_passes (forces between bodies, for the impact
    // sequence and the report); none: nullptr
    const contact::ContactPass *contact = nullptr;

    bool             damping = false; // set by the viscous-damping effect (effects.h), as gravity
    bool             gravity = false;
    double           gravity_x = 0.0, gravity_y = 0.0;
    CriticalTimeStep critical{};
  };

  /**
   * Builds the model; throws InputError for anything the scene got wrong.
   * `n_threads`: how many threads the force passes may use.
   */
  Model
  build_model(const Scene &scene, unsigned int n_threads = 1);
} // namespace rc_fdem::app
