#pragma once

#include <string>
#include <vector>

namespace rc_fdem::app
{
  /** One entry of a read scene: its full name ("Material concrete/Density") and value. */
  struct EntryValue
  {
    std::string name, value;
  };

  /**
   * The plausible range of a dimensioned entry, as documentation for
   * --print-parameters ("Plausible: 5e+05 to 2e+07 Pa"), or empty if the entry has
   * none. `section`: the subsection as declared ("Material <name>", "Model").
   */
  std::string
  plausible_range_text(const std::string &section, const std::string &entry);

  /**
   * Checks every entry that has a plausible range (and the strengths of a fracturing
   * material against each other). Outside its range, an entry is an InputError naming
   * the entry, the value, the range and the likely slip of units ("6.2 Pa ...: did you
   * mean 6.2e+06 Pa (MPa given as Pa)?"), unless `allow` ('Model/Allow implausible
   * values'): then it returns one line per value it let through, for the run to print.
   */
  std::vector<std::string>
  check_plausibility(const std::vector<EntryValue> &entries, bool allow, const std::string &file);
} // namespace rc_fdem::app
