#pragma once

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace rc_fdem::material
{
  /**
   * Fracture entries of a `Material <name>` subsection: whether the joints of its
   * bodies soften and break (paper 2.3), and the constants of the concrete joint law.
   * Off (the default), the joints keep the elastic penalty bond. SI units.
   * The law's own checks (e.g. fracture energy against the element size) need the
   * mesh; they are made when the model is built (see app/model.cc).
   */
  struct ConcreteFracture
  {
    bool   enabled                 = false;
    double tensile_strength        = 3.0e6;  // f_t, Pa
    double cohesion                = 6.0e6;  // c, Pa
    double friction_coefficient    = 0.8;    // mu, -
    double fracture_energy_mode_I  = 100.0;  // G_f, J/m^2
    double fracture_energy_mode_II = 500.0;  // G_II, J/m^2
    bool   shear_softening         = true;   // off: sliding is resisted by the penalty alone
    bool   cyclic                  = true;   // off: unloading along the secant (k_j / k_t = 1)
    double reload_stiffness_ratio  = 0.73;   // k_j / k_t when cyclic
    bool   strain_rate_effect      = false;  // tensile DIF, paper eqs. 6-7
    double compressive_strength    = 30.0e6; // f'c for the DIF, Pa
    double max_strength_factor     = 2.0;    // largest DIF applied, -
    double max_factor_rate         = 1.25e4; // largest rate of change of a point's DIF, 1/s
    double max_strain_rate         = 160.0;  // strain rates above count as this, 1/s
    bool   aggregate_interlock     = false;  // shear across broken joints (not in the paper)
    double aggregate_size          = 0.01;   // largest aggregate a, m

    /**
     * Declares the entries of the current subsection, each bound to its member of this
     * object (which must outlive the parsing); the initializers above are the defaults.
     */
    void
    declare_parameters(dealii::ParameterHandler &prm);

    /**
     * Checks the values read and completes the derived ones; `file` and `section` name
     * the source in errors.
     */
    void
    check_parameters(const std::string &file, const std::string &section);
  };
} // namespace rc_fdem::material
