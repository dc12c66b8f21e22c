#pragma once

#include <cstdarg>
#include <cstdio>
#include <string>

namespace rc_fdem
{
  /** printf into a std::string, for report lines (at most 511 characters each). */
  inline std::string
  format(const char *pattern, ...) __attribute__((format(printf, 1, 2)));

  inline std::string
  format(const char *pattern, ...)
  {
    char    buffer[512];
    va_list args;
    va_start(args, pattern);
    std::vsnprintf(buffer, sizeof buffer, pattern, args);
    va_end(args);
    return buffer;
  }
} // namespace rc_fdem
