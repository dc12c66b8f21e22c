#pragma once

#include <rc_fdem/loading/constraint.h>
#include <rc_fdem/loading/node_selector.h>
#include <rc_fdem/mesh/discrete_mesh.h>
#include <rc_fdem/time/nodal_state.h>

#include <string>
#include <vector>

namespace rc_fdem::output
{
  /**
   * A quantity written to the history file: the mean displacement or velocity of
   * the selected nodes, or the reaction of a constraint, in x or y.
   */
  struct Probe
  {
    enum class Quantity
    {
      displacement,
      velocity,
      reaction
    };
    std::string             name;
    Quantity                quantity  = Quantity::displacement;
    unsigned int            component = 1;
    loading::NodeSelector   selector;
    std::string             constraint_name;  // the 'Constraint' entry, resolved into `constraint`
    int                     constraint = -1;  // for reaction
    std::vector<unsigned int> nodes;

    /** Declares the current subsection's entries, bound to this object's members. */
    void
    declare_parameters(dealii::ParameterHandler &prm);
    /** Checks the values read and resolves the names; `section` names the source in errors. */
    void
    check_parameters(const std::vector<std::string> &body_names,
                     const std::vector<std::string> &constraint_names, const std::string &file,
                     const std::string &section);
    /** Selects the nodes; call once the mesh exists. */
    void
    setup(const mesh::DiscreteMesh &mesh, const std::string &file, const std::string &section);

    double
    value(const mesh::DiscreteMesh &mesh, const NodalState &state,
          const std::vector<loading::Constraint> &constraints) const;
  };
} // namespace rc_fdem::output
