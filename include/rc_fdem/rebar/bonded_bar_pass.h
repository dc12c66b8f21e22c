#pragma once
// Bars with their own nodes, tied to the concrete by bond (doc/theory/bonded_bars.md):
// the alternative to the paper's embedded bars for a line with `Bond model = bond-slip`.
// A bar is a chain of nodes at a fixed spacing along its axis; consecutive nodes are
// joined by steel segments (the steel law: yield, hardening, rupture) and bending
// springs (the bar's E I, so that a bar across a sliding crack acts as a dowel on the
// concrete around it); each node is tied to the point of the concrete triangle it lies
// in by a bond spring along the bar (the bond stress-slip law) and a foundation spring
// across it. Cracks then take their spacing from the bond: the concrete next to a crack
// is relieved over the length the bond needs to put the bar's force back into it.
//
// The pass integrates its own nodes (the same leapfrog as the solver's, with the
// solver's step): add_forces() at x(n) puts the bond reactions on the concrete nodes
// and advances the bar nodes to x(n + 1). Their kinetic energy, the springs' elastic
// energy and the bars' weight's potential are the pass's stored energy.

#include <rc_fdem/rebar/bond_stress_slip_law.h>
#include <rc_fdem/rebar/steel_law.h>
#include <rc_fdem/time/force_pass.h>

#include <array>
#include <string>
#include <vector>

namespace rc_fdem::rebar
{
  /** The bar nodes, structure-of-arrays. */
  struct BondedBarNodeSet
  {
    unsigned int n = 0;
    std::vector<double> reference_x, reference_y, x, y, vx, vy; // m, m/s (v: the last half step)
    std::vector<double> mass;                                    // kg
    // held in x or y by a fixed constraint whose box holds the node (a symmetry plane):
    // the inverse masses are zero there, as the solver's for its held nodes
    std::vector<unsigned char> held_x, held_y;
    std::vector<double>        inverse_mass_x, inverse_mass_y; // 1/kg, set by initialise_state()
    std::array<std::vector<unsigned int>, 3> host_node;          // the concrete triangle's nodes
    std::array<std::vector<double>, 3>       host_weight;        // barycentric weights of the node's point
    // D_m^-1 T of the host triangle (D_m its reference edges x_1 - x_0, x_2 - x_0, T the bar's
    // unit direction): the bar's current direction there is F T = (x_1 - x_0, x_2 - x_0) times it
    std::array<std::vector<double>, 2>       host_direction;
    std::vector<double> bond_area;            // bar surface the node's bond acts on, m^2
    std::vector<double> foundation_stiffness; // across the bar, N/m
    std::vector<unsigned int>   bond_law;
    std::vector<BondStressState> bond;
  };

  /** Steel segments between consecutive nodes. */
  struct BondedBarSegmentSet
  {
    unsigned int n = 0;
    std::vector<unsigned int> node0, node1;
    std::vector<double>       length, area; // reference length (m), steel area of the line (m^2)
    std::vector<unsigned int> steel_law;
    std::vector<unsigned int> bar; // index of the bar line
    std::vector<SteelState>   steel;
  };

  /** Bending springs at the interior nodes, between the segments before and after. */
  struct BondedBarKinkSet
  {
    unsigned int n = 0;
    std::vector<unsigned int> node_before, node, node_after, segment_before, segment_after;
    std::vector<double>       stiffness;      // E I / (mean segment length), N m / rad
    std::vector<double>       plastic_moment; // f_y d^3 / 6 per bar, N m
    std::vector<double>       plastic_angle;  // of psi = 2 tan(theta / 2), rad (state)
    std::vector<double>       plastic_work;   // J (state)
  };

  class BondedBarPass : public ForcePass
  {
  public:
    std::vector<SteelLaw>          steel_laws;
    std::vector<BondStressSlipLaw> bond_laws;
    std::vector<std::string>       bar_names;
    BondedBarNodeSet    nodes;
    BondedBarSegmentSet segments;
    BondedBarKinkSet    kinks;
    double gravity_x = 0.0, gravity_y = 0.0; // m/s^2, on the bar nodes

    /** Sizes the state arrays once the fixed data are filled (nodes at rest, unstrained). */
    void
    initialise_state();

    void
    add_forces(const NodalState &state, NodalLoads &loads, double time, double dt,
               bool with_energy) override;

    double
    stored_energy() const override
    {
      return stored;
    }
    double
    dissipated_energy() const override
    {
      return dissipated;
    }

    std::string
    effect_name() const override
    {
      return "bonded bars (own nodes, bond-slip)";
    }

    void
    history_names(std::vector<std::string> &names) const override;
    void
    history_values(std::vector<double> &values) const override;
    std::string
    report() const override;
    double
    stop_own_nodes(double dt) override;
    void
    save(checkpoint::CheckpointWriter &file, const std::string &prefix) const override;
    void
    load(const checkpoint::CheckpointReader &file, const std::string &prefix) override;

    /**
     * Stable step of the bar nodes on their own (their springs to each other and to
     * the concrete, the concrete held still), from the row sums of their stiffness, s.
     */
    double
    critical_time_step() const;

    /** Adds to `per_node` (N/m, the concrete nodes) the row sums the bond springs put there. */
    void
    add_concrete_stiffness(std::vector<double> &per_node) const;

    /** Segments whose steel has yielded (as of the last energy pass). */
    unsigned int
    n_yielded_segments() const
    {
      return n_yielded;
    }

  private:
    std::vector<double> force_x, force_y; // on the bar nodes, scratch
    double stored = 0.0, dissipated = 0.0;
    double kinetic = 0.0, steel_elastic = 0.0, bond_elastic = 0.0, bending_elastic = 0.0;
    double steel_dissipated = 0.0, bond_dissipated = 0.0, bending_dissipated = 0.0;
    unsigned int n_yielded = 0, n_ruptured = 0;
    double largest_strain = 0.0, largest_slip = 0.0;
  };
} // namespace rc_fdem::rebar
