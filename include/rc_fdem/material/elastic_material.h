#pragma once

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace rc_fdem::material
{
  /** Plane idealisation of the 2D model. */
  enum class PlaneModel
  {
    plane_stress,
    plane_strain
  };

  /**
   * Bulk and bond properties of one material: what the triangles (paper eq. 1) and
   * the penalty joints between them need. SI units throughout.
   */
  struct ElasticMaterial
  {
    std::string name;
    double      density         = 2400.0;  // kg/m^3
    double      young_modulus   = 30.0e9;  // Pa
    double      poisson_ratio   = 0.2;     // -
    double      viscous_damping = 0.0;     // Pa s, mu_bar of eq. (1)
    double      element_damping_ratio = 0.0; // -, of each triangle's highest mode (instead)

    /** Whether the triangles of this material get a viscous term. */
    bool
    damped() const
    {
      return viscous_damping > 0.0 || element_damping_ratio > 0.0;
    }
    double      joint_normal_penalty     = 0.0; // Pa, p_n (joint stiffness p_n / h)
    double      joint_tangential_penalty = 0.0; // Pa, p_t

    /** Shear modulus mu = E / (2 (1 + nu)). */
    double
    shear_modulus() const
    {
      return young_modulus / (2.0 * (1.0 + poisson_ratio));
    }

    /** First Lame constant of the 2D model (reduced for plane stress). */
    double
    lame_lambda(const PlaneModel plane) const
    {
      const double nu = poisson_ratio;
      if (plane == PlaneModel::plane_strain)
        return young_modulus * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
      return young_modulus * nu / (1.0 - nu * nu);
    }

    /** Speed of the fastest (dilatational) wave of the 2D model, m/s. */
    double
    dilatational_wave_speed(const PlaneModel plane) const;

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
