#include <rc_fdem/app/version.h>

// Set for this file alone by CMakeLists.txt, so that a new commit rebuilds one file.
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
