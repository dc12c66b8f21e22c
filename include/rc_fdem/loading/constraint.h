#pragma once

#include <rc_fdem/loading/node_selector.h>
#include <rc_fdem/time/nodal_state.h>

#include <string>
#include <vector>

namespace rc_fdem::loading
{
  /**
   * Prescribed velocity of a set of nodes in x, y or both (zero: a fixed support).
   * Applied by setting the nodes' velocity and their inverse mass in that direction
   * to zero, so the explicit update keeps the value with no test per node.
   */
  struct Constraint
  {
    std::string  name;
    NodeSelector selector;
    bool         constrain_x = true, constrain_y = true;
    double       velocity_x = 0.0, velocity_y = 0.0; // m/s
    std::vector<unsigned int> nodes;                  // filled by apply()

    /** Declares the current subsection's entries, bound to this object's members. */
    void
    declare_parameters(dealii::ParameterHandler &prm);
    /** Checks the values read (the selector's body name); `section` names the source in errors. */
    void
    check_parameters(const std::vector<std::string> &body_names, const std::string &file,
                     const std::string &section);

    /** Selects the nodes and fixes their velocity in `state`. */
    void
    apply(const mesh::DiscreteMesh &mesh, NodalState &state, const std::string &file,
          const std::string &section);

    bool
    moves() const
    {
      return (constrain_x && velocity_x != 0.0) || (constrain_y && velocity_y != 0.0);
    }

    /**
     * Reaction force on the nodes, R = -f (the support balances every other force
     * on a node whose velocity it holds), summed per direction; zero in a free
     * direction.
     */
    void
    reaction(const NodalState &state, double &rx, double &ry) const;
  };
} // namespace rc_fdem::loading
