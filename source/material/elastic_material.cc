#include <rc_fdem/base/input_error.h>
#include <rc_fdem/base/parameter_binding.h>
#include <rc_fdem/material/elastic_material.h>

#include <cmath>

namespace rc_fdem::material
{
  using dealii::Patterns::Double;

  double
  ElasticMaterial::dilatational_wave_speed(const PlaneModel plane) const
  {
    return std::sqrt((lame_lambda(plane) + 2.0 * shear_modulus()) / density);
  }

  void
  ElasticMaterial::declare_parameters(dealii::ParameterHandler &prm)
  {
    add_parameter(prm, "Density", density, "Mass density [kg/m^3].", Double(0.0));
    add_parameter(prm, "Young's modulus", young_modulus,
                  "Young's modulus E [Pa].",
                  Double(0.0), "30e9");
    add_parameter(prm, "Poisson's ratio", poisson_ratio,
                  "Poisson's ratio nu [-].",
                  Double(0.0, 0.4999));
    add_parameter(prm, "Viscous damping", viscous_damping,
                  "Viscous damping coefficient mu_bar of paper eq. (1), Cauchy stress "
                  "mu_bar * D with D the rate of deformation [Pa s]. 0 switches the "
                  "viscous term off (the kernel without it is used). One value for "
                  "every triangle of the material; see also Element damping ratio.",
                  Double(0.0));
    add_parameter(prm, "Element damping ratio", element_damping_ratio,
                  "Instead of Viscous damping: the damping ratio (fraction of critical) "
                  "of each triangle's highest free mode, from which each triangle gets "
                  "its own viscosity eta = ratio / (the mode's damping ratio per unit "
                  "eta), about ratio x 2 h sqrt(E rho) for a triangle of size h. The "
                  "mesh-scale modes are then damped alike on every mesh, and the "
                  "structure's low modes less and less as the mesh is refined "
                  "(doc/theory/time_integration.md). 0: off.",
                  Double(0.0, 10.0));
    add_parameter(prm, "Joint normal penalty", joint_normal_penalty,
                  "Normal penalty p_n of the joints between triangles [Pa]; the joint "
                  "stiffness per unit area is p_n / h, h the element size across the "
                  "joint. 0 means 10 x Young's modulus.",
                  Double(0.0));
    add_parameter(prm, "Joint tangential penalty", joint_tangential_penalty,
                  "Tangential penalty p_t of the joints [Pa]. 0 means equal to the "
                  "normal penalty.",
                  Double(0.0));
  }

  void
  ElasticMaterial::check_parameters(const std::string &file, const std::string &section)
  {
    if (density <= 0.0)
      throw InputError(file, section + "/Density", "must be positive");
    if (young_modulus <= 0.0)
      throw InputError(file, section + "/Young's modulus", "must be positive");
    if (viscous_damping > 0.0 && element_damping_ratio > 0.0)
      throw InputError(file, section + "/Element damping ratio",
                       "cannot be combined with Viscous damping (both are set): give one of "
                       "the two");
    if (joint_normal_penalty == 0.0)
      joint_normal_penalty = 10.0 * young_modulus;
    if (joint_tangential_penalty == 0.0)
      joint_tangential_penalty = joint_normal_penalty;
  }
} // namespace rc_fdem::material
