#include <rc_fdem/app/version.h>

// Written by CMakeLists.txt at configure time; only this file includes it.
#include <rc_fdem_version.h>

#ifndef RC_FDEM_VERSION
#  define RC_FDEM_VERSION "unknown"
#endif
#ifndef RC_FDEM_GIT_COMMIT
#  define RC_FDEM_GIT_COMMIT ""
#endif

namespace rc_fdem::app
{
  std::string
  version_string()
  {
    const std::string commit = RC_FDEM_GIT_COMMIT;
    return std::string("rc_fdem ") + RC_FDEM_VERSION +
           (commit.empty() ? std::string() : " (git " + commit + ")");
  }
} // namespace rc_fdem::app
