#pragma once

#include <string>

namespace rc_fdem::app
{
  /** "rc_fdem <version> (git <commit>)": the commit as known when the build was
   *  configured, "+changes" when the work tree differed from it; no git: the version. */
  std::string
  version_string();
} // namespace rc_fdem::app
