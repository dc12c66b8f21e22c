#include <rc_fdem/app/reinforcement_input.h>
#include <rc_fdem/app/name_lists.h>
#include <rc_fdem/base/input_error.h>
#include <rc_fdem/base/parameter_binding.h>
#include <rc_fdem/rebar/bond_slip_law.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace rc_fdem::app
{
  namespace
  {
    using dealii::ParameterHandler;
    namespace Patterns = dealii::Patterns;

    const Patterns::List name_list(Patterns::Anything(), 0, Patterns::List::max_int_value, ",");

    // the 'Pull-out zone' entry's names, for the entry and for its error messages
    const std::vector<std::pair<std::string, BarLineInput::PullOutZone>> pull_out_zones = {
      {"crossing", BarLineInput::PullOutZone::crossing},
      {"crack spacing", BarLineInput::PullOutZone::crack_spacing},
      {"tapered crack spacing", BarLineInput::PullOutZone::tapered}};

    const std::vector<std::pair<std::string, BarLineInput::BondModel>> bond_models = {
      {"crack slip", BarLineInput::BondModel::crack_slip},
      {"bond-slip", BarLineInput::BondModel::bond_slip}};

    std::string
    name_of(const BarLineInput::PullOutZone zone)
    {
      for (const auto &[name, value] : pull_out_zones)
        if (value == zone)
          return name;
      return "";
    }

    void
    declare_steel(ParameterHandler &prm, SteelInput &s)
    {
      add_parameter(prm, "Elastic modulus", s.law.elastic_modulus, "E_s of the steel [Pa].",
                    Patterns::Double(0.0), "200e9");
      add_parameter(prm, "Yield stress", s.law.yield_stress, "f_y [Pa] (required).",
                    Patterns::Double(0.0));
      add_parameter(prm, "Ultimate stress", s.law.ultimate_stress,
                    "f_u [Pa], reached at the ultimate strain (required, >= f_y).",
                    Patterns::Double(0.0));
      add_parameter(prm, "Hardening onset strain", s.law.hardening_onset_strain,
                    "eps_sh, end of the yield plateau [-] (required, >= f_y / E_s).",
                    Patterns::Double(0.0));
      add_parameter(prm, "Ultimate strain", s.law.ultimate_strain,
                    "eps_u, strain at f_u; the bar breaks past it [-] (required).",
                    Patterns::Double(0.0));
      add_parameter(prm, "Hardening exponent", s.law.hardening_exponent,
                    "p of the power-law hardening branch [-]; 1: linear hardening.",
                    Patterns::Double(1.0));
      add_parameter(prm, "Unloading beta", s.unloading_beta,
                    "beta of the slip-strain unloading curve at a crack (paper eq. 10) [-].",
                    Patterns::Double(0.0));
      add_parameter(prm, "Post-yield slip coefficient", s.post_yield_slip_coefficient,
                    "c_pl of the post-yield slip envelope s = s_y + c_pl (f_u - f_y)[MPa] "
                    "(eps - eps_sh) [1/MPa] (see doc/theory/reinforcement.md 2.2).",
                    Patterns::Double(0.0));
      add_parameter(prm, "Density", s.density,
                    "Density of the steel [kg/m^3]: the mass of a bar line with 'Bond model = "
                    "bond-slip' (embedded bars add no mass).",
                    Patterns::Double(0.0));
    }

    void
    declare_bar(ParameterHandler &prm, BarLineInput &b)
    {
      add_parameter(prm, "Steel", b.steel_name, "Steel of the bars (a name from 'Steels').",
                    Patterns::Anything());
      add_pair(prm, "Start point", b.start_x, b.start_y, "Start of the bar line x, y [m].");
      add_pair(prm, "End point", b.end_x, b.end_y, "End of the bar line x, y [m].");
      add_parameter(prm, "Bars in line", b.count,
                    "Identical bars side by side out of the plane that this line stands for "
                    "(e.g. 2 bars of a layer, or the 2 legs of a closed stirrup). Area and "
                    "dowel shear count all of them; the slip law is per bar.",
                    Patterns::Integer(1));
      add_parameter(prm, "Bar diameter", b.diameter, "Diameter of one bar [m] (required).",
                    Patterns::Double(0.0));
      add_parameter(prm, "Bar area", b.bar_area, "Cross-section of one bar [m^2]; 0: pi D^2 / 4.",
                    Patterns::Double(0.0));
      add_parameter(prm, "Copies", b.copies,
                    "Number of copies of the line, each shifted by 'Copy offset' from the "
                    "last (stirrups at a spacing).",
                    Patterns::Integer(1));
      add_pair(prm, "Copy offset", b.offset_x, b.offset_y,
               "Shift between consecutive copies dx, dy [m].");
      add_parameter(prm, "Curvature length", b.curvature_length,
                    "L_c of the dowel shear (paper eq. 11) [m]; 0: the length that makes "
                    "eq. 11 a bar on an elastic foundation (doc/theory/reinforcement.md 2.4).",
                    Patterns::Double(0.0));
      add_parameter(prm, "Foundation coefficient", b.foundation_coefficient,
                    "c1 of the foundation modulus under the dowel, used when 'Curvature "
                    "length' is 0 [-].",
                    Patterns::Double(0.0));
      add_parameter(prm, "Crack spacing", b.crack_spacing,
                    "Spacing l_cr of the cracks along the bar in the adjacent-crack "
                    "reduction of the slip (paper eqs. 12-13) [m]: a property of the "
                    "member (cover, bar, bond), e.g. the mean crack spacing of fib Model "
                    "Code 2010 7.6.4. 0: half the element size at each bar joint, as in the "
                    "paper; that ties the bar's response at a crack to the mesh "
                    "(doc/mesh_convergence.md).",
                    Patterns::Double(0.0));
      add_selection(prm, "Pull-out zone", b.pull_out, pull_out_zones,
                    "What pulls out of the concrete as one crack (doc/theory/reinforcement.md "
                    "5.9). 'crossing': every crossing of the bar with an open joint is a crack "
                    "of its own, as in the paper; the openings of neighbouring crossings then "
                    "add up along the bar while its strain at each stays that of a single "
                    "narrow crack. 'crack spacing': the open crossings within about l_cr / 2 "
                    "of each other ('Crack spacing') pull out as one crack of their summed "
                    "opening. 'tapered crack spacing': the same zone, with each neighbour's "
                    "weight falling linearly with its distance, to zero at l_cr, so that "
                    "a crossing near the zone's edge enters it gradually.");
      add_selection(prm, "Bond model", b.bond_model, bond_models,
                    "How the bars hold to the concrete. 'crack slip': embedded in the "
                    "triangles (they stretch with them) and slipping only where a crack "
                    "crosses them, by the slip-strain law of the paper (eqs. 8-13). "
                    "'bond-slip': a chain of nodes of their own ('Bar node spacing' apart), "
                    "steel segments and the bar's bending stiffness between them, each node "
                    "tied to the concrete by a bond stress-slip law along the bar (fib Model "
                    "Code 2010, 'Bond strength', 'Slip at bond strength') and the foundation "
                    "modulus across it (doc/theory/bonded_bars.md): the cracks then take their "
                    "spacing from the bond, not from the mesh. 'Crack spacing', 'Pull-out "
                    "zone', 'Curvature length' and 'Strain probe' are of the crack slip model.");
      add_parameter(prm, "Bond strength", b.bond_strength,
                    "tau_max of the bond stress-slip law [Pa] ('Bond model = bond-slip'); 0: "
                    "2.5 sqrt(f_c[MPa]) MPa, fib Model Code 2010 for good bond in confined "
                    "concrete (pull-out).",
                    Patterns::Double(0.0));
      add_parameter(prm, "Slip at bond strength", b.bond_peak_slip,
                    "s_1 of the bond stress-slip law [m] ('Bond model = bond-slip'); the "
                    "plateau ends at 2 s_1, the bond falls to 0.4 tau_max at 10 s_1.",
                    Patterns::Double(0.0));
      add_parameter(prm, "Bar node spacing", b.node_spacing,
                    "Distance of the nodes of a bar with 'Bond model = bond-slip' [m]: a "
                    "discretisation of the bar, to be well below the bond's transfer length "
                    "(about 0.1 m in the Toronto beams) and near the concrete's element size.",
                    Patterns::Double(0.0));
      add_parameter(prm, "Curvature yield weight", b.curvature_yield_weight,
                    "Weight of the yield reduction by the dowel's bending [-]; 0: none.",
                    Patterns::Double(0.0, 1.0));
      add_parameter(prm, "Strain probe", b.probe_text,
                    "Empty, or a point x, y [m]: history.csv gets the strain of the bar "
                    "element nearest to it and of the nearest bar joint (crack).",
                    Patterns::Anything());
    }

    // The scene entry a message of make_steel_law() is about.
    std::string
    steel_entry(const std::string &message)
    {
      const std::pair<const char *, const char *> names[] = {
        {"elastic_modulus", "Elastic modulus"}, {"yield_stress", "Yield stress"},
        {"ultimate_stress", "Ultimate stress"}, {"hardening_onset", "Hardening onset strain"},
        {"ultimate_strain", "Ultimate strain"}, {"hardening_exponent", "Hardening exponent"}};
      // the message starts with the quantity it is about: 'steel law: <quantity> ...'
      const std::string prefix = "steel law: ";
      for (const auto &[key, entry] : names)
        if (message.compare(prefix.size(), std::string(key).size(), key) == 0)
          return entry;
      return "Yield stress";
    }
  } // namespace

  void
  declare_reinforcement_lists(ParameterHandler &prm, ReinforcementLists &lists)
  {
    add_parameter(prm, "Steels", lists.steels,
                  "Names of the reinforcing steels; each has a subsection 'Steel <name>'.",
                  name_list);
    add_parameter(prm, "Bars", lists.bars,
                  "Names of the bar lines (reinforcement); each has a subsection 'Bar <name>'. "
                  "Empty: no reinforcement, and the time step runs nothing for it.",
                  name_list);
  }

  ReinforcementNames
  reinforcement_names(const ReinforcementLists &lists, const std::string &file)
  {
    ReinforcementNames names{checked_names(lists.steels, "Steels", file),
                             checked_names(lists.bars, "Bars", file)};
    if (!names.bars.empty() && names.steels.empty())
      throw InputError(file, "Steels", "lists no steel, but 'Bars' lists bars");
    return names;
  }

  void
  declare_reinforcement_sections(ParameterHandler &prm, const ReinforcementNames &names,
                                 ReinforcementInput &in)
  {
    in.steels.resize(names.steels.size());
    in.bars.resize(names.bars.size());
    for (unsigned int i = 0; i < names.steels.size(); ++i)
      {
        in.steels[i].name = names.steels[i];
        prm.enter_subsection("Steel " + names.steels[i]);
        declare_steel(prm, in.steels[i]);
        prm.leave_subsection();
      }
    for (unsigned int i = 0; i < names.bars.size(); ++i)
      {
        in.bars[i].name = names.bars[i];
        prm.enter_subsection("Bar " + names.bars[i]);
        declare_bar(prm, in.bars[i]);
        prm.leave_subsection();
      }
  }

  void
  check_reinforcement(ReinforcementInput &in, const ReinforcementNames &names,
                      const std::string &file)
  {
    for (SteelInput &s : in.steels)
      {
        const std::string section = "Steel " + s.name;
        try
          {
            rebar::make_steel_law(s.law);
          }
        catch (const std::invalid_argument &e)
          {
            throw InputError(file, section + "/" + steel_entry(e.what()), e.what());
          }
        if (s.post_yield_slip_coefficient <= 0.0)
          throw InputError(file, section + "/Post-yield slip coefficient", "must be positive");
        if (s.law.ultimate_stress <= s.law.yield_stress)
          throw InputError(file, section + "/Ultimate stress",
                           "must exceed 'Yield stress' (the slip envelope after yield needs "
                           "f_u > f_y)");
      }
    for (BarLineInput &b : in.bars)
      {
        const std::string section = "Bar " + b.name;
        const auto it = std::find(names.steels.begin(), names.steels.end(), b.steel_name);
        if (it == names.steels.end())
          throw InputError(file, section + "/Steel",
                           "'" + b.steel_name + "' is not one of the steels listed in 'Steels'");
        b.steel = it - names.steels.begin();
        if (std::hypot(b.end_x - b.start_x, b.end_y - b.start_y) <= 0.0)
          throw InputError(file, section + "/End point", "the bar has zero length (end = start)");
        if (b.diameter <= 0.0)
          throw InputError(file, section + "/Bar diameter", "must be positive");
        // copies closer than a bar diameter lie in one another (a forgotten offset puts
        // them all on the first)
        if (const double shift = std::hypot(b.offset_x, b.offset_y); b.copies > 1 && shift < b.diameter)
          {
            std::ostringstream problem;
            problem << "the " << b.copies << " copies of the line are " << shift
                    << " m apart, less than the bar diameter " << b.diameter
                    << " m: they lie on one another (give the spacing, e.g. '0.3, 0')";
            throw InputError(file, section + "/Copy offset", problem.str());
          }
        if (b.bar_area == 0.0)
          b.bar_area = 0.25 * M_PI * b.diameter * b.diameter;
        if (b.curvature_length == 0.0 && b.foundation_coefficient <= 0.0)
          throw InputError(file, section + "/Foundation coefficient",
                           "must be positive when 'Curvature length' is 0");
        if (b.pull_out != BarLineInput::PullOutZone::crossing && b.crack_spacing <= 0.0)
          throw InputError(file, section + "/Pull-out zone",
                           "'" + name_of(b.pull_out) + "' needs a positive 'Crack spacing' (with 0, l_cr is "
                           "half the element size at each crossing and the zone would be a "
                           "property of the mesh)");
        if (b.bond_model == BarLineInput::BondModel::bond_slip)
          {
            if (!(b.bond_peak_slip > 5e-5))
              throw InputError(file, section + "/Slip at bond strength",
                               "must exceed the bond law's elastic slip, 5e-5 m");
            if (!(b.node_spacing > 0.0))
              throw InputError(file, section + "/Bar node spacing", "must be positive");
            if (!b.probe_text.empty())
              throw InputError(file, section + "/Strain probe",
                               "is of the crack slip model; a bar with 'Bond model = bond-slip' "
                               "reports its largest strain and slip in history.csv");
          }
        if (!b.probe_text.empty())
          {
            const auto parts = split_list(b.probe_text);
            double     v[2]  = {0.0, 0.0};
            bool       ok    = parts.size() == 2;
            for (unsigned int k = 0; ok && k < 2; ++k)
              {
                char *end = nullptr;
                v[k]      = std::strtod(parts[k].c_str(), &end);
                ok        = end != parts[k].c_str() && *end == '\0' && std::isfinite(v[k]);
              }
            if (!ok)
              throw InputError(file, section + "/Strain probe",
                               "'" + b.probe_text + "' is not empty and not a point 'x, y'");
            b.probe = true, b.probe_x = v[0], b.probe_y = v[1];
          }
      }
  }
} // namespace rc_fdem::app
