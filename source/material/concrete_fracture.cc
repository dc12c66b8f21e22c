#include <rc_fdem/base/input_error.h>
#include <rc_fdem/base/parameter_binding.h>
#include <rc_fdem/material/concrete_fracture.h>

namespace rc_fdem::material
{
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;

  void
  ConcreteFracture::declare_parameters(dealii::ParameterHandler &prm)
  {
    add_parameter(prm, "Fracture", enabled,
                  "Concrete joints (paper 2.3): the joints of bodies of this material "
                  "soften past the tensile or shear strength and break. false: they keep "
                  "the elastic penalty bond and none of the entries below is used.",
                  Bool());
    add_parameter(prm, "Tensile strength", tensile_strength,
                  "Tensile strength f_t [Pa].",
                  Double(0.0), "3e6");
    add_parameter(prm, "Cohesion", cohesion,
                  "Shear strength c of a joint without normal stress [Pa].",
                  Double(0.0), "6e6");
    add_parameter(prm, "Friction coefficient", friction_coefficient,
                  "Shear strength gain per unit compressive stress, f_s = c + mu sigma_c [-].",
                  Double(0.0));
    add_parameter(prm, "Fracture energy mode I", fracture_energy_mode_I,
                  "Energy G_f dissipated per unit crack area in opening [J/m^2]. Must "
                  "exceed (4/3) h (k f_t)^2 / p_n for the largest element size h and "
                  "strength factor k.",
                  Double(0.0));
    add_parameter(prm, "Fracture energy mode II", fracture_energy_mode_II,
                  "Energy G_II dissipated per unit crack area in sliding without normal "
                  "stress [J/m^2]. Must exceed (1/2) h (k c)^2 / p_t, the energy of the "
                  "linear pre-peak shear branch.",
                  Double(0.0));
    add_parameter(prm, "Shear softening", shear_softening,
                  "Sliding softens and damages the joint (Mohr-Coulomb strength, coupled "
                  "damage). false: sliding is resisted by the penalty p_t / h alone and "
                  "only opening damages the joint.",
                  Bool());
    add_parameter(prm, "Cyclic tension", cyclic,
                  "Unloading inside the softening branch along k_t and reloading along "
                  "k_j = 'Reload stiffness ratio' k_t (Reinhardt). false: unloading and "
                  "reloading along the secant to the origin.",
                  Bool());
    add_parameter(prm, "Reload stiffness ratio", reload_stiffness_ratio,
                  "k_j / k_t of the cyclic tension model [-].",
                  Double(0.0, 1.0));
    add_parameter(prm, "Strain rate effect", strain_rate_effect,
                  "Dynamic increase factor of the strengths from the joint's opening "
                  "rate (paper eqs. 6-7, Malvar and Ross). false: factor 1, no rate "
                  "computed.",
                  Bool());
    add_parameter(prm, "Compressive strength", compressive_strength,
                  "Static compressive strength f'c of the dynamic increase factor and of "
                  "aggregate interlock [Pa].",
                  Double(0.0), "30e6");
    add_parameter(prm, "Maximum strength factor", max_strength_factor,
                  "Largest dynamic increase factor applied [-].",
                  Double(1.0));
    add_parameter(prm, "Maximum strength factor rate", max_factor_rate,
                  "Largest rate of change of a joint point's dynamic increase factor "
                  "[1/s]: it moves by at most this x dt per step, so that noise in the "
                  "opening rate cannot drive it, and by the same amount per unit time on "
                  "any mesh and time step (1.25e4/s: from 1 to 2 in 80 us).",
                  Double(0.0), "1.25e4");
    add_parameter(prm, "Maximum strain rate", max_strain_rate,
                  "Strain rates above this count as this in the dynamic increase "
                  "factor [1/s].",
                  Double(0.0));
    add_parameter(prm, "Aggregate interlock", aggregate_interlock,
                  "Broken joints keep carrying shear by aggregate interlock, up to the "
                  "crack-shear stress of the Modified Compression Field Theory, "
                  "0.18 sqrt(f'c) / (0.31 + 24 w / (a + 16)) (MPa, mm), tapered to zero "
                  "at an opening w of one aggregate size (doc/theory/concrete_joint.md). "
                  "Not in the paper. false: a broken joint carries nothing; its faces "
                  "meet only through contact.",
                  Bool());
    add_parameter(prm, "Aggregate size", aggregate_size,
                  "Largest aggregate a of aggregate interlock [m].",
                  Double(0.0));
  }

  void
  ConcreteFracture::check_parameters(const std::string &file, const std::string &section)
  {
    if (!enabled)
      return;
    if (cyclic && !(reload_stiffness_ratio > 0.0))
      throw InputError(file, section + "/Reload stiffness ratio", "must be positive");
    if (!strain_rate_effect)
      max_strength_factor = 1.0;
    if (aggregate_interlock && !(aggregate_size > 0.0))
      throw InputError(file, section + "/Aggregate size",
                       "must be positive when 'Aggregate interlock' is true");
    if (aggregate_interlock && !(compressive_strength > 0.0))
      throw InputError(file, section + "/Compressive strength",
                       "must be positive when 'Aggregate interlock' is true");
  }
} // namespace rc_fdem::material
