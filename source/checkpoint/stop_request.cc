#include <rc_fdem/checkpoint/stop_request.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdint>
#include <ctime>

namespace rc_fdem::checkpoint
{
  namespace
  {
    std::atomic<int> requested{-1}; // -1: no stop; else the signal (0: the program)
    std::atomic<std::int64_t> first_signal_ns{0}; // monotonic clock at the first signal
    static_assert(std::atomic<int>::is_always_lock_free && std::atomic<std::int64_t>::is_always_lock_free,
                  "the signal handler needs lock-free flags");

    // A second signal sooner than this after the first is the same request: `timeout`,
    // batch schedulers and `kill -- -PGID` signal the process and then its whole process
    // group, so one stop arrives twice within microseconds.
    constexpr std::int64_t same_request_ns = 2'000'000'000;

    std::int64_t
    monotonic_ns() // clock_gettime is async-signal-safe (POSIX)
    {
      timespec now{};
      clock_gettime(CLOCK_MONOTONIC, &now);
      return std::int64_t(now.tv_sec) * 1'000'000'000 + now.tv_nsec;
    }

    extern "C" void
    on_stop_signal(const int signal_number)
    {
      const std::int64_t now = monotonic_ns();
      if (requested.load(std::memory_order_relaxed) < 0)
        {
          first_signal_ns.store(now, std::memory_order_relaxed);
          requested.store(signal_number, std::memory_order_relaxed);
          return;
        }
      if (now - first_signal_ns.load(std::memory_order_relaxed) < same_request_ns)
        return;
      // a second Ctrl-C, given on purpose: end the program at once, as without the handler
      std::signal(signal_number, SIG_DFL);
      std::raise(signal_number);
    }
  } // namespace

  void
  install_stop_handlers()
  {
    std::signal(SIGINT, on_stop_signal);
    std::signal(SIGTERM, on_stop_signal);
  }

  bool
  stop_requested()
  {
    return requested.load(std::memory_order_relaxed) >= 0;
  }

  void
  request_stop(const int signal_number)
  {
    requested.store(signal_number, std::memory_order_relaxed);
  }

  int
  stop_signal()
  {
    return std::max(0, requested.load(std::memory_order_relaxed));
  }
} // namespace rc_fdem::checkpoint
