#include <rc_fdem/base/input_error.h>
#include <rc_fdem/base/parameter_binding.h>
#include <rc_fdem/loading/node_selector.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace rc_fdem::loading
{
  namespace
  {
    const dealii::Patterns::List point_pattern(dealii::Patterns::Double(), 2, 2, ",");
  } // namespace

  void
  NodeSelector::declare_parameters(dealii::ParameterHandler &prm)
  {
    add_selection(prm, "Selector", kind, {{"box", Kind::box}, {"nearest vertex", Kind::nearest_vertex}},
                  "How nodes are chosen, in the reference configuration: every node "
                  "inside a box, or every copy of the mesh vertex nearest to a point.");
    add_parameter(prm, "Box lower corner", lower, "Box: lower corner x, y [m].", point_pattern);
    add_parameter(prm, "Box upper corner", upper, "Box: upper corner x, y [m].", point_pattern);
    add_parameter(prm, "Point", point, "Nearest vertex: the point x, y [m].", point_pattern);
    add_parameter(prm, "Body", body_name,
                  "Only nodes of this body (a name from 'Bodies'), or 'all'.",
                  dealii::Patterns::Anything());
  }

  void
  NodeSelector::check_parameters(const std::vector<std::string> &body_names,
                                 const std::string              &file,
                                 const std::string              &section)
  {
    body = -1;
    if (body_name != "all")
      {
        const auto it = std::find(body_names.begin(), body_names.end(), body_name);
        if (it == body_names.end())
          throw InputError(file, section + "/Body",
                           "'" + body_name + "' is not one of the bodies listed in 'Bodies'");
        body = it - body_names.begin();
      }
    if (kind == Kind::box && !(upper[0] >= lower[0] && upper[1] >= lower[1]))
      throw InputError(file, section + "/Box upper corner",
                       "must not lie below or to the left of the lower corner");
  }

  std::vector<unsigned int>
  NodeSelector::select(const mesh::DiscreteMesh &mesh, const std::string &file,
                       const std::string &section) const
  {
    std::vector<unsigned int> nodes;
    auto in_body = [&](const unsigned int node) {
      return body < 0 ||
             mesh.triangle_body[node % mesh.n_triangles] == static_cast<unsigned int>(body);
    };
    if (kind == Kind::box)
      {
        for (unsigned int i = 0; i < mesh.n_nodes(); ++i)
          if (in_body(i) && mesh.reference_x[i] >= lower[0] && mesh.reference_x[i] <= upper[0] &&
              mesh.reference_y[i] >= lower[1] && mesh.reference_y[i] <= upper[1])
            nodes.push_back(i);
        if (nodes.empty())
          {
            std::ostringstream msg;
            msg << "the box from (" << lower << ") to (" << upper << ") contains no node"
                << (body >= 0 ? " of the chosen body" : "");
            throw InputError(file, section + "/Selector", msg.str());
          }
      }
    else
      {
        unsigned int nearest_vertex = 0;
        double       best           = std::numeric_limits<double>::infinity();
        for (unsigned int i = 0; i < mesh.n_nodes(); ++i)
          if (in_body(i))
            {
              const double d = std::hypot(mesh.reference_x[i] - point[0], mesh.reference_y[i] - point[1]);
              if (d < best)
                best = d, nearest_vertex = mesh.node_vertex[i];
            }
        if (best == std::numeric_limits<double>::infinity())
          throw InputError(file, section + "/Body", "the chosen body has no node");
        for (unsigned int i = 0; i < mesh.n_nodes(); ++i)
          if (in_body(i) && mesh.node_vertex[i] == nearest_vertex)
            nodes.push_back(i);
      }
    return nodes;
  }
} // namespace rc_fdem::loading
