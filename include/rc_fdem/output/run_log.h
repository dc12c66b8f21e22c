#pragma once

#include <chrono>
#include <fstream>
#include <iosfwd>
#include <string>

namespace rc_fdem::output
{
  /** A time as the run log prints it: "1.234e-05 s" (4 significant digits). */
  std::string
  seconds_text(double seconds);

  /**
   * What a run tells its user: every line goes to the console at once (flushed, so a
   * redirected or killed run keeps what it printed) and, once a file is attached, to
   * log.txt in the output folder, which also gets the lines printed before.
   */
  class RunLog
  {
  public:
    explicit RunLog(std::ostream &console);

    /** Prints `text` (one or more lines; a final newline is added if missing). */
    void
    print(const std::string &text);

    /** From now on the log is also written to `file`, starting with what came before. */
    void
    attach_file(const std::string &file, bool append = false);

  private:
    std::ostream &console;
    std::string   before_file;
    std::ofstream file;
  };

  /**
   * When to print a progress line: every `interval` seconds of wall time. It only
   * reads the clock (every few steps) and the step count, never the solver's state,
   * so what is printed cannot change what is computed.
   */
  class ProgressMeter
  {
  public:
    /** `interval` <= 0: a line at every check. `first_step`: where this process
     *  started (a restart's step), so that the rate counts the steps it has done. */
    ProgressMeter(unsigned long n_steps, double dt, double interval, unsigned long first_step = 0);

    /** Whether a line is due after `steps_done` steps. */
    bool
    due(unsigned long steps_done);

    /** "  progress: t = ... of ... s (42.0 %), 1234 steps/s, about 5 min left". */
    std::string
    line(unsigned long steps_done, double time);

  private:
    using Clock = std::chrono::steady_clock;
    unsigned long     n_steps, first_step;
    double            dt, interval;
    Clock::time_point start, last;
  };
} // namespace rc_fdem::output
