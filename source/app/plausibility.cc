#include <rc_fdem/app/plausibility.h>
#include <rc_fdem/base/input_error.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

namespace rc_fdem::app
{
  namespace
  {
    // A unit slip: the value was given in `name` instead of the SI unit; multiplying by
    // `factor` gives the SI value.
    struct Slip
    {
      double      factor;
      const char *name;
    };

    const Slip pa_slips[]      = {{1e6, "MPa given as Pa"}, {1e9, "GPa given as Pa"}, {1e3, "kPa given as Pa"}};
    const Slip m_slips[]       = {{1e-3, "mm given as m"}, {1e-2, "cm given as m"}};
    const Slip m2_slips[]      = {{1e-6, "mm^2 given as m^2"}, {1e-4, "cm^2 given as m^2"}};
    const Slip kg_slips[]      = {{1e-3, "g given as kg"}, {1e3, "t given as kg"}};
    const Slip density_slips[] = {{1e3, "t/m^3 given as kg/m^3"}};
    const Slip accel_slips[]   = {{1e-3, "mm/s^2 given as m/s^2"}};
    const Slip energy_slips[]  = {{1e3, "N/mm given as J/m^2"}};

    /**
     * Plausible ranges of the dimensioned entries, SI units. Wide: they catch slips of
     * units (a factor 1e3 or more), not unusual materials. `zero`: 0 means "not given"
     * or "derived" for this entry and is always accepted.
     */
    struct Range
    {
      const char *section; // the subsection's first word: Model, Material, Steel, Bar, Body, Impact, Contact
      const char *entry;
      double      low, high;
      const char *unit;
      bool        zero;
      const Slip *slips;
      int         n_slips;
    };

#define RC_SLIPS(s) s, int(sizeof(s) / sizeof(s[0]))
    const Range ranges[] = {
      {"Model", "Thickness", 1e-3, 10.0, "m", false, RC_SLIPS(m_slips)},
      {"Model", "Gravitational acceleration", -100.0, 100.0, "m/s^2", true, RC_SLIPS(accel_slips)},
      {"Material", "Density", 100.0, 25000.0, "kg/m^3", false, RC_SLIPS(density_slips)},
      {"Material", "Young's modulus", 1e5, 1e12, "Pa", false, RC_SLIPS(pa_slips)},
      {"Material", "Tensile strength", 5e5, 2e7, "Pa", false, RC_SLIPS(pa_slips)},
      {"Material", "Cohesion", 1e5, 1e8, "Pa", false, RC_SLIPS(pa_slips)},
      {"Material", "Compressive strength", 1e6, 3e8, "Pa", false, RC_SLIPS(pa_slips)},
      {"Material", "Friction coefficient", 0.0, 2.0, "", true, nullptr, 0},
      {"Material", "Fracture energy mode I", 0.1, 1e4, "J/m^2", false, RC_SLIPS(energy_slips)},
      {"Material", "Fracture energy mode II", 0.1, 1e5, "J/m^2", false, RC_SLIPS(energy_slips)},
      {"Material", "Aggregate size", 1e-4, 0.2, "m", true, RC_SLIPS(m_slips)},
      {"Steel", "Elastic modulus", 1e10, 5e11, "Pa", false, RC_SLIPS(pa_slips)},
      {"Steel", "Yield stress", 1e8, 3e9, "Pa", true, RC_SLIPS(pa_slips)},
      {"Steel", "Ultimate stress", 1e8, 4e9, "Pa", true, RC_SLIPS(pa_slips)},
      {"Bar", "Bar diameter", 1e-3, 0.1, "m", true, RC_SLIPS(m_slips)},
      {"Bar", "Bar area", 1e-7, 1e-2, "m^2", true, RC_SLIPS(m2_slips)},
      {"Body", "Mass", 1e-3, 1e5, "kg", true, RC_SLIPS(kg_slips)},
      {"Impact", "Drop-weight mass", 1e-3, 1e5, "kg", true, RC_SLIPS(kg_slips)},
      {"Contact", "Friction coefficient", 0.0, 2.0, "", true, nullptr, 0},
    };
#undef RC_SLIPS

    const char *const allow_entry = "Model/Allow implausible values";

    std::string
    first_word(const std::string &section)
    {
      return section.substr(0, section.find(' '));
    }

    const Range *
    range_of(const std::string &section, const std::string &entry)
    {
      const std::string kind = first_word(section);
      for (const auto &r : ranges)
        if (kind == r.section && entry == r.entry)
          return &r;
      return nullptr;
    }

    std::string
    g(const double x)
    {
      char buffer[32];
      std::snprintf(buffer, sizeof buffer, "%g", x);
      return buffer;
    }

    std::string
    with_unit(const double x, const char *unit)
    {
      return g(x) + (*unit ? std::string(" ") + unit : std::string());
    }

    std::string
    range_text(const Range &r)
    {
      return with_unit(r.low, "") + " to " + with_unit(r.high, r.unit) + (r.zero && r.low > 0.0 ? " (or 0)" : "");
    }

    // "6.2 Pa is outside ...: did you mean 6.2e+06 Pa (MPa given as Pa)?". Every slip
    // that lands in the range is offered: a wide range (Young's modulus of any material)
    // holds both 2e8 and 2e11 for a given 200, and only the user knows which was meant.
    std::string
    problem_text(const Range &r, const double x)
    {
      std::string text = with_unit(x, r.unit) + " is outside the plausible range " + range_text(r);
      std::string offers;
      for (int i = 0; i < r.n_slips; ++i)
        if (const double y = x * r.slips[i].factor; std::abs(y) >= r.low && std::abs(y) <= r.high)
          offers += (offers.empty() ? "" : " or ") + with_unit(y, r.unit) + " (" + r.slips[i].name + ")";
      return offers.empty() ? text : text + ": did you mean " + offers + "?";
    }
  } // namespace

  std::string
  plausible_range_text(const std::string &section, const std::string &entry)
  {
    const Range *r = range_of(section, entry);
    return r ? "Plausible: " + range_text(*r) + "; outside, an input error unless '" + allow_entry + "'." :
               "";
  }

  std::vector<std::string>
  check_plausibility(const std::vector<EntryValue> &entries, const bool allow, const std::string &file)
  {
    std::vector<std::string> allowed;
    auto refuse = [&](const std::string &name, const std::string &problem) {
      if (!allow)
        throw InputError(file, name, problem + " (to run it anyway: 'set Allow implausible values = true' in subsection Model)");
      allowed.push_back(name + ": " + problem);
    };
    // the strengths of each material, to compare them
    std::map<std::string, std::map<std::string, std::string>> material;
    for (const auto &e : entries)
      {
        const auto        slash   = e.name.rfind('/');
        const std::string section = slash == std::string::npos ? "" : e.name.substr(0, slash);
        const std::string entry   = e.name.substr(slash + 1);
        if (first_word(section) == "Material")
          material[section][entry] = e.value;
        const Range *r = range_of(section, entry);
        if (!r)
          continue;
        std::stringstream items(e.value);
        for (std::string item; std::getline(items, item, ',');)
          {
            const double x = std::strtod(item.c_str(), nullptr);
            if ((x == 0.0 && r->zero) || (x >= r->low && x <= r->high))
              continue;
            refuse(e.name, problem_text(*r, x));
            break;
          }
      }
    for (auto &[section, values] : material)
      if (values["Fracture"] == "true")
        {
          const double ft = std::strtod(values["Tensile strength"].c_str(), nullptr);
          const double fc = std::strtod(values["Compressive strength"].c_str(), nullptr);
          if (fc < ft)
            refuse(section + "/Compressive strength",
                   with_unit(fc, "Pa") + " is below the tensile strength " + with_unit(ft, "Pa") +
                     " of the material; concrete is about ten times stronger in compression");
        }
    return allowed;
  }
} // namespace rc_fdem::app
