#include <rc_fdem/base/input_error.h>
#include <rc_fdem/base/parameter_binding.h>
#include <rc_fdem/contact/contact_settings.h>


namespace rc_fdem::contact
{
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;

  void
  ContactSettings::declare_parameters(dealii::ParameterHandler &prm)
  {
    add_parameter(prm, "Contact", enabled,
                  "Bodies touch each other, and fragments of fracturing bodies touch "
                  "(potential contact force, Coulomb friction). Only triangles on a free "
                  "boundary or on a broken joint are searched; a scene of one body "
                  "without fracture has no contact pass whatever this says.",
                  Bool());
    add_parameter(prm, "Normal penalty", normal_penalty,
                  "Contact penalty p_n [Pa]: a flat contact of length L between triangles "
                  "of heights H1, H2 over it has the stiffness 3 p_n t L (1/H1 + 1/H2). "
                  "0: for each pair of bodies, the smaller Young's modulus of their materials.",
                  Double(0.0));
    add_parameter(prm, "Tangential penalty ratio", tangential_penalty_ratio,
                  "Stiffness of the sticking friction spring of a contact, p_t = ratio "
                  "p_n t [N/m] (t the thickness) [-].",
                  Double(0.0));
    add_parameter(prm, "Friction coefficient", friction_coefficient,
                  "Coulomb friction coefficient mu of every contact [-]; 0: frictionless.",
                  Double(0.0));
    add_parameter(prm, "Detection buffer", buffer,
                  "Enlargement of every box for the NBS search [m]; the search is redone "
                  "when a node has moved half of it. 0: a quarter of the smallest edge "
                  "of the triangles that can touch.",
                  Double(0.0));
  }

  void
  ContactSettings::check_parameters(const std::string &file, const std::string &section) const
  {
    if (friction_coefficient > 0.0 && tangential_penalty_ratio <= 0.0)
      throw InputError(file, section + "/Tangential penalty ratio",
                       "must be positive when the friction coefficient is (the sticking "
                       "spring carries the friction force)");
  }
} // namespace rc_fdem::contact
