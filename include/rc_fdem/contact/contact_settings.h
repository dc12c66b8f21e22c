#pragma once

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace rc_fdem::contact
{
  /**
   * The scene's `Contact` subsection: whether bodies and fragments touch, and the
   * penalty and friction of every contact. SI units. Zero for the penalty and the
   * buffer means "derived when the model is built" (see app/build_contact.cc).
   */
  struct ContactSettings
  {
    bool   enabled                  = true;
    double normal_penalty           = 0.0; // p_n, Pa; 0: per body pair, the smaller Young's modulus
    double tangential_penalty_ratio = 1.0; // p_t = ratio p_n t_h (N/m), -
    double friction_coefficient     = 0.0; // mu, -
    double buffer                   = 0.0; // m; 0: a quarter of the smallest candidate edge

    /**
     * Declares the entries of the current subsection, each bound to its member of this
     * object (which must outlive the parsing); the initializers above are the defaults.
     */
    void
    declare_parameters(dealii::ParameterHandler &prm);

    /** Checks the values read; `file` and `section` name the source in errors. */
    void
    check_parameters(const std::string &file, const std::string &section) const;
  };
} // namespace rc_fdem::contact
