#include <rc_fdem/checkpoint/stop_request.h>

#include <atomic>
#include <algorithm>
#include <csignal>

namespace rc_fdem::checkpoint
{
  namespace
  {
    std::atomic<int> requested{-1}; // -1: no stop; else the signal (0: the program)
    static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free flag");

    extern "C" void
    on_stop_signal(const int signal_number)
    {
      requested.store(signal_number, std::memory_order_relaxed);
      std::signal(signal_number, SIG_DFL); // a second Ctrl-C ends the program at once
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
