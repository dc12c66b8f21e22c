#include <rc_fdem/output/run_log.h>

#include <cmath>
#include <cstdio>
#include <ostream>

namespace rc_fdem::output
{
  std::string
  seconds_text(const double seconds)
  {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.4g s", seconds);
    return buffer;
  }

  RunLog::RunLog(std::ostream &console)
    : console(console)
  {}

  void
  RunLog::print(const std::string &text)
  {
    const std::string lines = text.empty() || text.back() != '\n' ? text + '\n' : text;
    console << lines << std::flush;
    if (file.is_open())
      file << lines << std::flush;
    else
      before_file += lines;
  }

  void
  RunLog::attach_file(const std::string &name, const bool append)
  {
    file.open(name, append ? std::ios::app : std::ios::out);
    file << before_file << std::flush;
    before_file.clear();
  }

  namespace
  {
    std::string
    duration(const double s)
    {
      char buffer[32];
      if (s < 90.0)
        std::snprintf(buffer, sizeof buffer, "%.0f s", s);
      else if (s < 5400.0)
        std::snprintf(buffer, sizeof buffer, "%.0f min", s / 60.0);
      else
        std::snprintf(buffer, sizeof buffer, "%.1f h", s / 3600.0);
      return buffer;
    }
  } // namespace

  ProgressMeter::ProgressMeter(const unsigned long n_steps, const double dt, const double interval,
                               const unsigned long first_step)
    : n_steps(n_steps)
    , first_step(first_step)
    , dt(dt)
    , interval(interval)
    , start(Clock::now())
    , last(start)
  {}

  bool
  ProgressMeter::due(const unsigned long steps_done)
  {
    // the clock every 16 steps: a small scene takes microseconds per step
    if (steps_done % 16 != 0)
      return false;
    const auto now = Clock::now();
    if (interval > 0.0 && std::chrono::duration<double>(now - last).count() < interval)
      return false;
    last = now;
    return true;
  }

  std::string
  ProgressMeter::line(const unsigned long steps_done, const double time)
  {
    const double wall    = std::chrono::duration<double>(Clock::now() - start).count();
    const double rate    = wall > 0.0 ? double(steps_done - first_step) / wall : 0.0;
    const double percent = n_steps > 0 ? 100.0 * double(steps_done) / double(n_steps) : 100.0;
    char         buffer[256];
    std::snprintf(buffer, sizeof buffer,
                  "  progress: t = %.4g s of %.4g s (%.1f %%), step %lu of %lu, %.4g steps/s, %s",
                  time, n_steps * dt, percent, steps_done, n_steps, rate,
                  rate > 0.0 ? ("about " + duration((n_steps - steps_done) / rate) + " left").c_str() :
                               "time left unknown");
    return buffer;
  }
} // namespace rc_fdem::output
