#pragma once

#include <string>
#include <vector>

namespace rc_fdem::app
{
  /** A comma-separated list of a scene entry, split and trimmed. */
  std::vector<std::string>
  split_list(const std::string &list);

  /**
   * The names of the list entry `entry` (e.g. 'Bodies') as written, `list`; throws
   * InputError naming `file` and the entry if a name is listed twice.
   */
  std::vector<std::string>
  checked_names(const std::string &list, const std::string &entry, const std::string &file);
} // namespace rc_fdem::app
