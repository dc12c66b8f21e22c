#include <rc_fdem/base/input_error.h>
#include <rc_fdem/base/parameter_binding.h>
#include <rc_fdem/output/probe.h>

#include <algorithm>

namespace rc_fdem::output
{
  void
  Probe::declare_parameters(dealii::ParameterHandler &prm)
  {
    selector.declare_parameters(prm);
    add_selection(prm, "Quantity", quantity,
                  {{"displacement", Quantity::displacement},
                   {"velocity", Quantity::velocity},
                   {"reaction", Quantity::reaction}},
                  "displacement [m] or velocity [m/s]: mean over the selected nodes; "
                  "reaction [N]: force that a constraint exerts on its nodes.");
    add_selection(prm, "Component", component, {{"x", 0u}, {"y", 1u}}, "Direction.");
    add_parameter(prm, "Constraint", constraint_name,
                  "Reaction: the constraint (a name from 'Constraints').",
                  dealii::Patterns::Anything());
  }

  void
  Probe::check_parameters(const std::vector<std::string> &body_names,
                          const std::vector<std::string> &constraint_names,
                          const std::string &file, const std::string &section)
  {
    if (quantity == Quantity::reaction)
      {
        const auto it = std::find(constraint_names.begin(), constraint_names.end(), constraint_name);
        if (it == constraint_names.end())
          throw InputError(file, section + "/Constraint",
                           "'" + constraint_name + "' is not one of the constraints listed in 'Constraints'");
        constraint = it - constraint_names.begin();
      }
    else
      selector.check_parameters(body_names, file, section);
  }

  void
  Probe::setup(const mesh::DiscreteMesh &mesh, const std::string &file, const std::string &section)
  {
    if (quantity != Quantity::reaction)
      nodes = selector.select(mesh, file, section);
  }

  double
  Probe::value(const mesh::DiscreteMesh &mesh, const NodalState &state,
               const std::vector<loading::Constraint> &constraints) const
  {
    if (quantity == Quantity::reaction)
      {
        double rx, ry;
        constraints[constraint].reaction(state, rx, ry);
        return component == 0 ? rx : ry;
      }
    double sum = 0.0;
    for (const unsigned int i : nodes)
      {
        if (quantity == Quantity::displacement)
          sum += component == 0 ? state.x[i] - mesh.reference_x[i] : state.y[i] - mesh.reference_y[i];
        else
          sum += component == 0 ? state.vx[i] : state.vy[i];
      }
    return sum / nodes.size();
  }
} // namespace rc_fdem::output
