#include <rc_fdem/base/input_error.h>
#include <rc_fdem/base/parameter_binding.h>
#include <rc_fdem/loading/constraint.h>

namespace rc_fdem::loading
{
  void
  Constraint::declare_parameters(dealii::ParameterHandler &prm)
  {
    selector.declare_parameters(prm);
    add_flags(prm, "Directions", {{"x", &constrain_x}, {"y", &constrain_y}},
              "Which velocity components are prescribed.");
    add_pair(prm, "Velocity", velocity_x, velocity_y,
             "Prescribed velocity x, y [m/s]; only the listed directions are used.");
  }

  void
  Constraint::check_parameters(const std::vector<std::string> &body_names,
                               const std::string &file, const std::string &section)
  {
    selector.check_parameters(body_names, file, section);
  }

  void
  Constraint::apply(const mesh::DiscreteMesh &mesh, NodalState &state, const std::string &file,
                    const std::string &section)
  {
    nodes = selector.select(mesh, file, section);
    for (const unsigned int i : nodes)
      {
        if (constrain_x)
          state.vx[i] = velocity_x, state.inverse_mass_x[i] = 0.0;
        if (constrain_y)
          state.vy[i] = velocity_y, state.inverse_mass_y[i] = 0.0;
      }
  }

  void
  Constraint::reaction(const NodalState &state, double &rx, double &ry) const
  {
    rx = ry = 0.0;
    for (const unsigned int i : nodes)
      {
        if (constrain_x)
          rx -= state.fx[i];
        if (constrain_y)
          ry -= state.fy[i];
      }
  }
} // namespace rc_fdem::loading
