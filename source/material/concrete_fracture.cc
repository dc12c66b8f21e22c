#include <rc_fdem/base/input_error.h>
#include <rc_fdem/material/concrete_fracture.h>

namespace rc_fdem::material
{
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;

  void
  ConcreteFracture::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.declare_entry("Fracture", "false", Bool(),
                      "Concrete joints (paper 2.3): the joints of bodies of this material "
                      "soften past the tensile or shear strength and break. false: they keep "
                      "the elastic penalty bond and none of the entries below is used.");
    prm.declare_entry("Tensile strength", "3e6", Double(0.0), "Tensile strength f_t [Pa].");
    prm.declare_entry("Cohesion", "6e6", Double(0.0),
                      "Shear strength c of a joint without normal stress [Pa].");
    prm.declare_entry("Friction coefficient", "0.8", Double(0.0),
                      "Shear strength gain per unit compressive stress, f_s = c + mu sigma_c [-].");
    prm.declare_entry("Fracture energy mode I", "100", Double(0.0),
                      "Energy G_f dissipated per unit crack area in opening [J/m^2]. Must "
                      "exceed (4/3) h (k f_t)^2 / p_n for the largest element size h and "
                      "strength factor k.");
    prm.declare_entry("Fracture energy mode II", "500", Double(0.0),
                      "Energy G_II dissipated per unit crack area in sliding without normal "
                      "stress [J/m^2]. Must exceed (1/2) h (k c)^2 / p_t, the energy of the "
                      "linear pre-peak shear branch.");
    prm.declare_entry("Shear softening", "true", Bool(),
                      "Sliding softens and damages the joint (Mohr-Coulomb strength, coupled "
                      "damage). false: sliding is resisted by the penalty p_t / h alone and "
                      "only opening damages the joint.");
    prm.declare_entry("Cyclic tension", "true", Bool(),
                      "Unloading inside the softening branch along k_t and reloading along "
                      "k_j = 'Reload stiffness ratio' k_t (Reinhardt). false: unloading and "
                      "reloading along the secant to the origin.");
    prm.declare_entry("Reload stiffness ratio", "0.73", Double(0.0, 1.0),
                      "k_j / k_t of the cyclic tension model [-].");
    prm.declare_entry("Strain rate effect", "false", Bool(),
                      "Dynamic increase factor of the strengths from the joint's opening "
                      "rate (paper eqs. 6-7, Malvar and Ross). false: factor 1, no rate "
                      "computed.");
    prm.declare_entry("Compressive strength", "30e6", Double(0.0),
                      "Static compressive strength f'c of the dynamic increase factor and of "
                      "aggregate interlock [Pa].");
    prm.declare_entry("Maximum strength factor", "2", Double(1.0),
                      "Largest dynamic increase factor applied [-].");
    prm.declare_entry("Maximum strength factor rate", "1.25e4", Double(0.0),
                      "Largest rate of change of a joint point's dynamic increase factor "
                      "[1/s]: it moves by at most this x dt per step, so that noise in the "
                      "opening rate cannot drive it, and by the same amount per unit time on "
                      "any mesh and time step (1.25e4/s: from 1 to 2 in 80 us).");
    prm.declare_entry("Maximum strain rate", "160", Double(0.0),
                      "Strain rates above this count as this in the dynamic increase "
                      "factor [1/s].");
    prm.declare_entry("Aggregate interlock", "false", Bool(),
                      "Broken joints keep carrying shear by aggregate interlock, up to the "
                      "crack-shear stress of the Modified Compression Field Theory, "
                      "0.18 sqrt(f'c) / (0.31 + 24 w / (a + 16)) (MPa, mm), tapered to zero "
                      "at an opening w of one aggregate size (doc/theory/concrete_joint.md). "
                      "Not in the paper. false: a broken joint carries nothing; its faces "
                      "meet only through contact.");
    prm.declare_entry("Aggregate size", "0.01", Double(0.0),
                      "Largest aggregate a of aggregate interlock [m].");
  }

  void
  ConcreteFracture::parse_parameters(dealii::ParameterHandler &prm,
                                     const std::string        &file,
                                     const std::string        &section)
  {
    enabled                 = prm.get_bool("Fracture");
    tensile_strength        = prm.get_double("Tensile strength");
    cohesion                = prm.get_double("Cohesion");
    friction_coefficient    = prm.get_double("Friction coefficient");
    fracture_energy_mode_I  = prm.get_double("Fracture energy mode I");
    fracture_energy_mode_II = prm.get_double("Fracture energy mode II");
    shear_softening         = prm.get_bool("Shear softening");
    cyclic                  = prm.get_bool("Cyclic tension");
    reload_stiffness_ratio  = prm.get_double("Reload stiffness ratio");
    strain_rate_effect      = prm.get_bool("Strain rate effect");
    compressive_strength    = prm.get_double("Compressive strength");
    max_strength_factor     = prm.get_double("Maximum strength factor");
    max_factor_rate         = prm.get_double("Maximum strength factor rate");
    max_strain_rate         = prm.get_double("Maximum strain rate");
    aggregate_interlock     = prm.get_bool("Aggregate interlock");
    aggregate_size          = prm.get_double("Aggregate size");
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
