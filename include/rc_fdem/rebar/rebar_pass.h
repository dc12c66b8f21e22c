#pragma once
// The reinforcement in the time loop (doc/theory/reinforcement.md, section 5): bar
// elements inside the triangles and bar joints where the bars cross triangle edges,
// as a ForcePass that adds equivalent nodal forces to the parent triangles' nodes.

#include <rc_fdem/rebar/bond_slip_law.h>
#include <rc_fdem/rebar/steel_law.h>
#include <rc_fdem/time/critical_time_step.h>
#include <rc_fdem/time/force_pass.h>

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace rc_fdem::rebar
{
  /**
   * Bar elements, structure-of-arrays: the part of one bar inside one triangle.
   * Its end points are P = sum_a w_a x_a over the triangle's nodes (weights of the
   * begin point, and begin + change for the end point), so its current vector is
   * l = sum_a weight_change_a x_a and its strain the CST's stretch along the bar.
   */
  struct BarElementSet
  {
    unsigned int n = 0;
    std::array<std::vector<unsigned int>, 3> node;          // the parent triangle's nodes
    std::array<std::vector<double>, 3>       weight_begin;  // barycentric weights of the begin point
    std::array<std::vector<double>, 3>       weight_change; // end minus begin weights
    std::vector<double>       length;    // reference length L, m
    std::vector<double>       area;      // steel area of all bars of the line, m^2
    std::vector<unsigned int> steel_law; // index into RebarPass::steel_laws
    std::vector<unsigned int> bar;       // index into RebarPass::bar_names
    std::vector<SteelState>   steel;     // history
    std::vector<double>       stress;    // nominal stress of the last pass, Pa
  };

  /** What a bar joint is doing. */
  enum class BarJointStatus : unsigned char
  {
    bonded = 0, // concrete joint not open yet: penalty continuity
    open   = 1, // crack open: slip-strain law, dowel shear
    broken = 2  // the bar ruptured at the crack: no force
  };

  /**
   * Bar joints, structure-of-arrays: one per triangle edge a bar crosses. Side A is
   * the crossing point in the triangle before (smaller bar parameter), side B in the
   * triangle after, each as barycentric weights of that triangle's nodes. The gap
   * g = x_B - x_A is zero in the reference state.
   */
  struct BarJointSet
  {
    unsigned int n = 0;
    std::array<std::vector<unsigned int>, 3> node_a, node_b;
    std::array<std::vector<double>, 3>       weight_a, weight_b;
    std::vector<unsigned int> element_a, element_b; // bar elements on both sides (bar direction)
    // the crossed edge as two nodes of side A (current normal for the opening), or
    // edge_node0 == edge_node1 when no edge is known (then the bar direction is used)
    std::vector<unsigned int> edge_node0, edge_node1;
    std::vector<double> axial_penalty, transverse_penalty; // N/m, before the crack opens
    std::vector<double> opening_limit;   // delta_t of the concrete joint there, m (inf: never)
    std::vector<double> adjacent_factor; // alpha of eq. 13 ('Crack spacing', or l_cr = h / 2)
    std::vector<double> area;            // steel area of all bars of the line, m^2
    std::vector<double> count;           // bars in the line (dowel shear is per bar)
    std::vector<double> yield_weight;    // weight of the curvature yield reduction
    std::vector<unsigned int> steel_law, bond_law, bar;
    // Bond zones (doc/theory/reinforcement.md 5.9). Crossings of one physical bar (a copy
    // of a line) are consecutive and in order along it. Two open crossings j, k of the
    // same bar pull out together when |position_j - position_k| <= zone_reach_j +
    // zone_reach_k (l_cr / 4 each; 0: the crossing is a crack of its own, the paper's
    // model). Left empty, every crossing is its own zone.
    std::vector<double>       position;   // distance along its bar from the bar's start, m
    std::vector<double>       zone_reach; // l_cr / 4, or 0, m
    std::vector<unsigned int> bar_copy;   // running index of the physical bar
    // Tapered zones (empty: none): crossing k then counts in j's zone with the weight
    // 1 - |position_j - position_k| / (2 (zone_reach_j + zone_reach_k)), down to zero at
    // l_cr, instead of 1 out to l_cr / 2: the same zone in the dense limit, but a crossing
    // near the zone's edge enters it gradually with its distance.
    std::vector<unsigned char> zone_tapered;

    std::vector<BarJointStatus> status;
    std::vector<SteelState>     steel;
    std::vector<BondSlipState>  bond;
    std::vector<double> gap_x, gap_y;       // gap of the last pass, m
    std::vector<double> resist_x, resist_y; // force the joint exerts on side A, N
    std::vector<double> work;               // trapezoidal work done on the joint, J
    std::vector<double> work_at_opening;    // work when the crack opened, J
    std::vector<double> slip, dowel_force;  // last pass: pull-out S (m), dowel shear (N)

    // Fixed, from the bond-zone data: the crossings each crossing may pull out with
    // (itself included), as lists window_member[window_begin[j] .. window_begin[j + 1]),
    // with their weights window_weight (1, or the taper's).
    std::vector<unsigned int> window_begin, window_member;
    std::vector<double>       window_weight;
  };

  /** A history column: bar strain of one element and of one bar joint near a point. */
  struct BarStrainProbe
  {
    std::string  name;
    unsigned int element = 0;
    int          joint   = -1; // -1: the bar crosses no edge
  };

  class RebarPass : public ForcePass
  {
  public:
    std::vector<SteelLaw>    steel_laws;
    std::vector<BondSlipLaw> bond_laws;
    std::vector<std::string> bar_names;
    BarElementSet            elements;
    BarJointSet              bar_joints;
    std::vector<BarStrainProbe> probes;

    /** Sizes the state arrays after the fixed data are filled. */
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
      return "bars (embedding, bond, steel joints)";
    }

    void
    history_names(std::vector<std::string> &names) const override;
    void
    history_values(std::vector<double> &values) const override;
    void
    save(checkpoint::CheckpointWriter &file, const std::string &prefix) const override;
    void
    load(const checkpoint::CheckpointReader &file, const std::string &prefix) override;

    /**
     * The bars' stiffness for dt_critical, as rank-one terms: the axial E_s A / L of
     * each element, and per bar joint along the bar the larger of the bonded penalty
     * and the open joint's slip tangent, across it the larger of the penalty and the
     * dowels. `X`, `Y`: the reference positions. Appends to `terms`.
     */
    void
    add_stiffness_terms(std::vector<RankOneStiffness> &terms, const std::vector<double> &X,
                        const std::vector<double> &Y) const;

    /** Bar joints (crack crossings) whose steel has yielded, as of the last energy pass. */
    unsigned int
    n_yielded_joints() const
    {
      return n_joints_yielded;
    }

    /** Element state for output: 0 elastic, 1 yielded, 2 ruptured. */
    double
    element_state(unsigned int e) const;
    /** Strain at a bar joint: the crack strain once open, else the mean of its elements. */
    double
    joint_strain(unsigned int j) const;
    /** Axial force the bar joint carries (positive in tension), N. */
    double
    joint_axial_force(unsigned int j) const;
    /** Unit bar direction at bar joint j: the mean of its two elements' directions. */
    std::pair<double, double>
    crossing_direction(unsigned int j) const;

    // current unit direction of every element (scratch of the last pass)
    std::vector<double> direction_x, direction_y;

    /** Crossings that may pull out together with bar joint j, itself included. */
    unsigned int
    window_size(const unsigned int j) const
    {
      return bar_joints.window_begin[j + 1] - bar_joints.window_begin[j];
    }

    /** The weight of crossing k in the window of crossing j (0 if not a member). */
    double
    window_weight(unsigned int j, unsigned int k) const;

  private:
    // Scratch of a pass, per bar joint: gap, opening along the bar, whether it pulls out
    // (open, in this pass's zones), its share F_j(W_j) / m_j of its window's force, the
    // force R it exerts on side A while bonded and its penalty energy, the bar's
    // direction there (of joints not broken at the pass's start).
    std::vector<double>        gap_x_now, gap_y_now, opening_now, window_share, force_x_now, force_y_now,
                               energy_now, along_x_now, along_y_now;
    std::vector<unsigned char> pulls_out;

    /** The windows from position, zone_reach and bar_copy (or singletons without them). */
    void
    build_windows();

    double stored = 0.0, dissipated = 0.0, plastic_work = 0.0, joint_dissipated = 0.0;
    unsigned int n_yielded = 0, n_ruptured = 0, n_open = 0, n_broken = 0, n_joints_yielded = 0;
    double       largest_crack_strain = 0.0; // largest strain of an open bar joint
  };
} // namespace rc_fdem::rebar
