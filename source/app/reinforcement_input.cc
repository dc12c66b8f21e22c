#include <rc_fdem/app/reinforcement_input.h>
#include <rc_fdem/app/name_lists.h>
#include <rc_fdem/base/input_error.h>
#include <rc_fdem/rebar/bond_slip_law.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace rc_fdem::app
{
  namespace
  {
    using dealii::ParameterHandler;
    namespace Patterns = dealii::Patterns;

    const Patterns::List name_list(Patterns::Anything(), 0, Patterns::List::max_int_value, ",");
    const Patterns::List point_pattern(Patterns::Double(), 2, 2, ",");

    void
    declare_steel(ParameterHandler &prm)
    {
      prm.declare_entry("Elastic modulus", "200e9", Patterns::Double(0.0), "E_s of the steel [Pa].");
      prm.declare_entry("Yield stress", "0", Patterns::Double(0.0), "f_y [Pa] (required).");
      prm.declare_entry("Ultimate stress", "0", Patterns::Double(0.0),
                        "f_u [Pa], reached at the ultimate strain (required, >= f_y).");
      prm.declare_entry("Hardening onset strain", "0", Patterns::Double(0.0),
                        "eps_sh, end of the yield plateau [-] (required, >= f_y / E_s).");
      prm.declare_entry("Ultimate strain", "0", Patterns::Double(0.0),
                        "eps_u, strain at f_u; the bar breaks past it [-] (required).");
      prm.declare_entry("Hardening exponent", "2", Patterns::Double(1.0),
                        "p of the power-law hardening branch [-]; 1: linear hardening.");
      prm.declare_entry("Unloading beta", "1", Patterns::Double(0.0),
                        "beta of the slip-strain unloading curve at a crack (paper eq. 10) [-].");
      prm.declare_entry("Post-yield slip coefficient", "0.047", Patterns::Double(0.0),
                        "c_pl of the post-yield slip envelope s = s_y + c_pl (f_u - f_y)[MPa] "
                        "(eps - eps_sh) [1/MPa] (see doc/theory/reinforcement.md 2.2).");
    }

    void
    declare_bar(ParameterHandler &prm)
    {
      prm.declare_entry("Steel", "", Patterns::Anything(), "Steel of the bars (a name from 'Steels').");
      prm.declare_entry("Start point", "0, 0", point_pattern, "Start of the bar line x, y [m].");
      prm.declare_entry("End point", "0, 0", point_pattern, "End of the bar line x, y [m].");
      prm.declare_entry("Bars in line", "1", Patterns::Integer(1),
                        "Identical bars side by side out of the plane that this line stands for "
                        "(e.g. 2 bars of a layer, or the 2 legs of a closed stirrup). Area and "
                        "dowel shear count all of them; the slip law is per bar.");
      prm.declare_entry("Bar diameter", "0", Patterns::Double(0.0), "Diameter of one bar [m] (required).");
      prm.declare_entry("Bar area", "0", Patterns::Double(0.0),
                        "Cross-section of one bar [m^2]; 0: pi D^2 / 4.");
      prm.declare_entry("Copies", "1", Patterns::Integer(1),
                        "Number of copies of the line, each shifted by 'Copy offset' from the "
                        "last (stirrups at a spacing).");
      prm.declare_entry("Copy offset", "0, 0", point_pattern,
                        "Shift between consecutive copies dx, dy [m].");
      prm.declare_entry("Curvature length", "0", Patterns::Double(0.0),
                        "L_c of the dowel shear (paper eq. 11) [m]; 0: the length that makes "
                        "eq. 11 a bar on an elastic foundation (doc/theory/reinforcement.md 2.4).");
      prm.declare_entry("Foundation coefficient", "0.8", Patterns::Double(0.0),
                        "c1 of the foundation modulus under the dowel, used when 'Curvature "
                        "length' is 0 [-].");
      prm.declare_entry("Crack spacing", "0", Patterns::Double(0.0),
                        "Spacing l_cr of the cracks along the bar in the adjacent-crack "
                        "reduction of the slip (paper eqs. 12-13) [m]: a property of the "
                        "member (cover, bar, bond), e.g. the mean crack spacing of fib Model "
                        "Code 2010 7.6.4. 0: half the element size at each bar joint, as in the "
                        "paper; that ties the bar's response at a crack to the mesh "
                        "(doc/mesh_convergence.md).");
      prm.declare_entry("Curvature yield weight", "1", Patterns::Double(0.0, 1.0),
                        "Weight of the yield reduction by the dowel's bending [-]; 0: none.");
      prm.declare_entry("Strain probe", "", Patterns::Anything(),
                        "Empty, or a point x, y [m]: history.csv gets the strain of the bar "
                        "element nearest to it and of the nearest bar joint (crack).");
    }



    std::pair<double, double>
    point(ParameterHandler &prm, const std::string &entry)
    {
      const auto v = dealii::Utilities::string_to_double(split_list(prm.get(entry)));
      return {v[0], v[1]};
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
  declare_reinforcement_lists(ParameterHandler &prm)
  {
    prm.declare_entry("Steels", "", name_list,
                      "Names of the reinforcing steels; each has a subsection 'Steel <name>'.");
    prm.declare_entry("Bars", "", name_list,
                      "Names of the bar lines (reinforcement); each has a subsection 'Bar <name>'. "
                      "Empty: no reinforcement, and the time step runs nothing for it.");
  }

  ReinforcementNames
  reinforcement_names(ParameterHandler &lists, const std::string &file)
  {
    ReinforcementNames names{checked_names(lists, "Steels", file), checked_names(lists, "Bars", file)};
    if (!names.bars.empty() && names.steels.empty())
      throw InputError(file, "Steels", "lists no steel, but 'Bars' lists bars");
    return names;
  }

  void
  declare_reinforcement_sections(ParameterHandler &prm, const ReinforcementNames &names)
  {
    for (const auto &n : names.steels)
      {
        prm.enter_subsection("Steel " + n);
        declare_steel(prm);
        prm.leave_subsection();
      }
    for (const auto &n : names.bars)
      {
        prm.enter_subsection("Bar " + n);
        declare_bar(prm);
        prm.leave_subsection();
      }
  }

  ReinforcementInput
  parse_reinforcement(ParameterHandler &prm, const ReinforcementNames &names, const std::string &file)
  {
    ReinforcementInput in;
    for (const auto &n : names.steels)
      {
        const std::string section = "Steel " + n;
        prm.enter_subsection(section);
        SteelInput s;
        s.name                       = n;
        s.law.elastic_modulus        = prm.get_double("Elastic modulus");
        s.law.yield_stress           = prm.get_double("Yield stress");
        s.law.ultimate_stress        = prm.get_double("Ultimate stress");
        s.law.hardening_onset_strain = prm.get_double("Hardening onset strain");
        s.law.ultimate_strain        = prm.get_double("Ultimate strain");
        s.law.hardening_exponent     = prm.get_double("Hardening exponent");
        s.unloading_beta             = prm.get_double("Unloading beta");
        s.post_yield_slip_coefficient = prm.get_double("Post-yield slip coefficient");
        prm.leave_subsection();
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
        in.steels.push_back(s);
      }
    for (const auto &n : names.bars)
      {
        const std::string section = "Bar " + n;
        prm.enter_subsection(section);
        BarLineInput b;
        b.name = n;
        const std::string steel = prm.get("Steel");
        const auto it = std::find(names.steels.begin(), names.steels.end(), steel);
        if (it == names.steels.end())
          throw InputError(file, section + "/Steel",
                           "'" + steel + "' is not one of the steels listed in 'Steels'");
        b.steel = it - names.steels.begin();
        std::tie(b.start_x, b.start_y) = point(prm, "Start point");
        std::tie(b.end_x, b.end_y)     = point(prm, "End point");
        std::tie(b.offset_x, b.offset_y) = point(prm, "Copy offset");
        b.copies                 = prm.get_integer("Copies");
        b.count                  = prm.get_integer("Bars in line");
        b.diameter               = prm.get_double("Bar diameter");
        b.bar_area               = prm.get_double("Bar area");
        b.curvature_length       = prm.get_double("Curvature length");
        b.foundation_coefficient = prm.get_double("Foundation coefficient");
        b.curvature_yield_weight = prm.get_double("Curvature yield weight");
        b.crack_spacing          = prm.get_double("Crack spacing");
        const std::string probe  = prm.get("Strain probe");
        prm.leave_subsection();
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
        if (!probe.empty())
          {
            const auto parts = split_list(probe);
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
                               "'" + probe + "' is not empty and not a point 'x, y'");
            b.probe = true, b.probe_x = v[0], b.probe_y = v[1];
          }
        in.bars.push_back(b);
      }
    return in;
  }
} // namespace rc_fdem::app
