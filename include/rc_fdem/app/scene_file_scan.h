#pragma once

#include <string>

namespace rc_fdem::app
{
  /**
   * Reads the scene file as text and refuses what deal.II's ParameterHandler would
   * accept silently: a subsection opened twice or an entry set twice in one
   * subsection (the later value would replace the earlier without a word). Throws
   * InputError naming the entry (or subsection) and both lines.
   */
  void
  check_for_repetitions(const std::string &file);
} // namespace rc_fdem::app
