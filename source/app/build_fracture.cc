#include <rc_fdem/app/build_fracture.h>
#include <rc_fdem/base/input_error.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rc_fdem::app
{
  namespace
  {
    // The scene entry that a message of the concrete joint law's set-up is about.
    std::string
    fracture_entry(const std::string &message)
    {
      const std::pair<const char *, const char *> names[] = {
        {"mode-I fracture energy", "Fracture energy mode I"},
        {"mode-II fracture energy", "Fracture energy mode II"},
        {"tensile strength", "Tensile strength"},
        {"cohesion", "Cohesion"},
        {"friction", "Friction coefficient"},
        {"normal penalty", "Joint normal penalty"},
        {"tangential penalty", "Joint tangential penalty"},
        {"max strength factor", "Maximum strength factor"},
        {"reload stiffness", "Reload stiffness ratio"},
        {"compressive strength", "Compressive strength"},
        {"aggregate size", "Aggregate size"},
        {"max strain rate", "Maximum strain rate"}};
      for (const auto &[key, entry] : names)
        if (message.find(key) != std::string::npos)
          return entry;
      return "Fracture";
    }
  } // namespace

  void
  build_fracture_groups(const Scene &scene, Model &model)
  {
    std::vector<int> group_of_material(scene.materials.size(), -1);
    for (unsigned int m = 0; m < scene.materials.size(); ++m)
      if (scene.fracture[m].enabled)
        {
          group_of_material[m] = model.fracture_groups.size();
          model.fracture_groups.emplace_back();
          model.fracture_groups.back().material_name = scene.materials[m].name;
        }
    if (model.fracture_groups.empty())
      return;

    const joints::JointSet all  = model.joints;
    const auto             bond = model.bond_law;
    joints::JointSet      &E    = model.joints;
    E = joints::JointSet{};
    model.bond_law = joints::ElasticBondLaw{};
    for (unsigned int j = 0; j < all.n_joints; ++j)
      {
        const unsigned int material =
          scene.bodies[model.mesh.triangle_body[model.mesh.joints[j].triangle_a]].material;
        if (group_of_material[material] < 0)
          {
            E.push_back(all, j);
            model.bond_law.normal_stiffness.push_back(bond.normal_stiffness[j]);
            model.bond_law.tangential_stiffness.push_back(bond.tangential_stiffness[j]);
            continue;
          }
        auto &g = model.fracture_groups[group_of_material[material]];
        g.joints.push_back(all, j);
        g.mesh_joint.push_back(j);
      }

    for (unsigned int m = 0; m < scene.materials.size(); ++m)
      {
        if (group_of_material[m] < 0)
          continue;
        const auto &f       = scene.fracture[m];
        const auto &elastic = scene.materials[m];
        auto       &g       = model.fracture_groups[group_of_material[m]];
        g.points.assign(2 * g.joints.n_joints);
        joints::ConcreteJointProperties in;
        in.tensile_strength        = f.tensile_strength;
        in.cohesion                = f.cohesion;
        in.friction_coefficient    = f.friction_coefficient;
        in.fracture_energy_mode_I  = f.fracture_energy_mode_I;
        in.fracture_energy_mode_II = f.fracture_energy_mode_II;
        in.normal_penalty          = elastic.joint_normal_penalty;
        in.tangential_penalty      = elastic.joint_tangential_penalty;
        in.max_strength_factor     = f.strain_rate_effect ? f.max_strength_factor : 1.0;
        in.reload_stiffness_ratio  = f.cyclic ? f.reload_stiffness_ratio : 1.0;
        in.max_element_size        = 0.0;
        for (const double h : g.joints.element_size)
          in.max_element_size = std::max(in.max_element_size, h);
        if (g.joints.n_joints == 0) // no joint to check the energies against
          in.max_element_size = 1e-300;
        const std::string section = "Material " + elastic.name + "/";
        try
          {
            g.law = joints::make_concrete_joint_parameters(in);
            if (f.strain_rate_effect)
              g.dif = joints::make_tensile_dif_parameters(f.compressive_strength, f.max_strain_rate);
            g.aggregate_interlock = f.aggregate_interlock;
            if (f.aggregate_interlock)
              g.interlock = joints::make_aggregate_interlock_parameters(f.compressive_strength,
                                                                        f.aggregate_size);
          }
        catch (const std::invalid_argument &e)
          {
            throw InputError(scene.file, section + fracture_entry(e.what()), e.what());
          }
        g.max_factor_rate    = f.max_factor_rate;
        g.shear_softening    = f.shear_softening;
        g.strain_rate_effect = f.strain_rate_effect;
        g.select_passes();
      }
  }
} // namespace rc_fdem::app
