#pragma once
// Scene input of the reinforcement: the steels ('Steels', subsections 'Steel <name>')
// and the bar lines ('Bars', subsections 'Bar <name>'). See doc/parameters.md.

#include <rc_fdem/rebar/steel_law.h>

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace rc_fdem::app
{
  /** The defaults of a scene's steel: E_s = 200 GPa and p = 2; the rest is required. */
  inline rebar::SteelParameters
  default_steel_parameters()
  {
    rebar::SteelParameters p;
    p.elastic_modulus    = 200e9;
    p.hardening_exponent = 2.0;
    return p;
  }

  /** One reinforcing steel: the steel law and the constants of the bar at a crack. */
  struct SteelInput
  {
    std::string            name;
    rebar::SteelParameters law = default_steel_parameters();
    double                 unloading_beta              = 1.0;   // beta of eq. 10
    double                 post_yield_slip_coefficient = 0.047; // c_pl, 1/MPa
    double                 density                     = 7850.0; // kg/m^3 (bonded bars' mass)
  };

  /**
   * A line of bars in the plane model: `count` identical bars (or stirrup legs) side
   * by side out of the plane, from `start` to `end`, repeated `copies` times shifted
   * by `offset` (stirrups at a spacing). Area and dowel shear count every bar of the
   * line; the slip law is per bar (its diameter).
   */
  struct BarLineInput
  {
    /** What pulls out of the concrete as one crack (the 'Pull-out zone' entry). */
    enum class PullOutZone
    {
      crossing,      // every open crossing is a crack of its own (the paper)
      crack_spacing, // the open crossings within l_cr / 2 pull out as one crack
      tapered        // the same zone, the neighbours' weights falling to zero at l_cr
    };

    /** How the bar holds to the concrete (the 'Bond model' entry). */
    enum class BondModel
    {
      crack_slip, // embedded in the triangles, slip only at cracks (the paper)
      bond_slip   // own nodes, bond stress-slip along the bar (doc/theory/bonded_bars.md)
    };

    std::string  name;
    std::string  steel_name; // the 'Steel' entry, resolved into `steel`
    unsigned int steel = 0;
    double       start_x = 0.0, start_y = 0.0, end_x = 0.0, end_y = 0.0; // m
    unsigned int copies = 1;
    double       offset_x = 0.0, offset_y = 0.0;  // m, between copies
    unsigned int count    = 1;                    // bars of the line
    double       diameter = 0.0;                  // m, one bar
    double       bar_area = 0.0;                  // m^2, one bar
    double       curvature_length       = 0.0;    // L_c, m; 0: beam on elastic foundation
    double       foundation_coefficient = 0.8;    // c1 of the foundation modulus
    double       curvature_yield_weight = 1.0;    // weight of the yield reduction by curvature
    double       crack_spacing          = 0.0;    // l_cr of eqs. 12-13, m; 0: h / 2 per joint (paper)
    PullOutZone  pull_out = PullOutZone::crossing; // the 'Pull-out zone' entry
    BondModel    bond_model = BondModel::crack_slip; // the 'Bond model' entry
    double       bond_strength = 0.0;     // tau_max, Pa; 0: 2.5 sqrt(f_c) (fib MC 2010, pull-out)
    double       bond_peak_slip = 1e-3;   // s_1, m
    double       node_spacing   = 0.0125; // bonded bars: distance of the bar's nodes, m
    std::string  probe_text;                      // the 'Strain probe' entry: empty, or 'x, y'
    bool         probe = false;                   // strain probe near (probe_x, probe_y)
    double       probe_x = 0.0, probe_y = 0.0;

    double total_area() const { return count * bar_area; }
  };

  struct ReinforcementInput
  {
    std::vector<SteelInput>   steels;
    std::vector<BarLineInput> bars;

    bool empty() const { return bars.empty(); }
  };

  /** The two name lists 'Steels' and 'Bars' as written. */
  struct ReinforcementLists
  {
    std::string steels, bars;
  };

  /** Declares the two lists (pass 1 and pass 2 of read_scene), bound to `lists`. */
  void
  declare_reinforcement_lists(dealii::ParameterHandler &prm, ReinforcementLists &lists);

  /** Names read in pass 1, checked for duplicates. */
  struct ReinforcementNames
  {
    std::vector<std::string> steels, bars;
  };
  ReinforcementNames
  reinforcement_names(const ReinforcementLists &lists, const std::string &file);

  /**
   * Declares 'Steel <name>' and 'Bar <name>' for every name (or for '<name>' in the doc),
   * bound to one steel and one bar line of `in` per name (sized here; `in` must keep
   * them where they are until the file is parsed).
   */
  void
  declare_reinforcement_sections(dealii::ParameterHandler &prm, const ReinforcementNames &names,
                                 ReinforcementInput &in);

  /** Checks the values read and completes them; throws InputError naming file, entry and problem. */
  void
  check_reinforcement(ReinforcementInput &in, const ReinforcementNames &names,
                      const std::string &file);
} // namespace rc_fdem::app
