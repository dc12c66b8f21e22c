#pragma once

#include <rc_fdem/base/input_error.h>

#include <optional>
#include <string>
#include <vector>

namespace rc_fdem::app
{
  /**
   * Reads the scene file as text and refuses what deal.II's ParameterHandler would
   * accept silently: a subsection opened twice or an entry set twice in one
   * subsection (the later value would replace the earlier without a word), also
   * across the files it includes. Throws InputError naming the entry (or
   * subsection) and both lines.
   */
  void
  check_for_repetitions(const std::string &file);

  /**
   * The names of the subsections opened at the top level of the scene file and of
   * the files it includes, in the order they appear (e.g. "Impact 1").
   */
  std::vector<std::string>
  top_level_subsections(const std::string &file);

  /** A place in a scene file or in one of the fragments it includes. */
  struct SceneLine
  {
    std::string  file;
    unsigned int line;
  };

  /**
   * Where the scene `file` sets the entry `path` ("Steel stirrup/Yield stress") or
   * opens the subsection `path` ("Body beam"), itself or in a fragment it includes;
   * nullopt if it does neither (the entry took its default).
   */
  std::optional<SceneLine>
  where_set(const std::string &file, const std::string &path);

  /**
   * The error `e` about the scene `file`, pointing into the included fragment when
   * the entry it names is set there (the checks after parsing know only the scene
   * they read): "error in ss2a.prm, included fragment saatci_common.prm line 118,
   * entry ...". Any other error is returned as it is.
   */
  InputError
  pointing_into_fragment(const InputError &e, const std::string &file);

  /**
   * 'include <fragment>' lines: a relative fragment path is taken relative to the
   * folder of the file that includes it (deal.II 9.4 opens it relative to the working
   * directory). The text of `file` with every include line's path made absolute, line
   * for line (so that deal.II's messages keep their line numbers); empty if the file
   * has no include line. A fragment must exist and include nothing itself.
   */
  std::string
  text_with_resolved_includes(const std::string &file);
} // namespace rc_fdem::app
