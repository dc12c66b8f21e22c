#pragma once

#include <rc_fdem/mesh/discrete_mesh.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>

#include <string>
#include <vector>

namespace rc_fdem::loading
{
  /**
   * Chooses nodes by geometry in the reference configuration: all nodes inside a
   * box, or all copies of the mesh vertex nearest to a point. Optionally limited to
   * one body. Selecting nothing is an input error.
   */
  struct NodeSelector
  {
    enum class Kind
    {
      box,
      nearest_vertex
    };
    Kind             kind = Kind::box;
    dealii::Point<2> lower, upper; // box corners, m
    dealii::Point<2> point;        // for nearest_vertex, m
    std::string      body_name = "all"; // the 'Body' entry, resolved into `body`
    int              body = -1;    // -1: every body

    /**
     * Declares the entries of the current subsection, each bound to its member of this
     * object (which must outlive the parsing); the initializers above are the defaults.
     */
    void
    declare_parameters(dealii::ParameterHandler &prm);

    /** `body_names` resolves the 'Body' entry; `section` names the source in errors. */
    void
    check_parameters(const std::vector<std::string> &body_names,
                     const std::string              &file,
                     const std::string              &section);

    /** The selected nodes, in increasing order; throws InputError if there are none. */
    std::vector<unsigned int>
    select(const mesh::DiscreteMesh &mesh, const std::string &file,
           const std::string &section) const;
  };
} // namespace rc_fdem::loading
