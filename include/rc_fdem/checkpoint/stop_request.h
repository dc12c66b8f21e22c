#pragma once

namespace rc_fdem::checkpoint
{
  /**
   * A graceful stop: SIGINT and SIGTERM only set a flag (all a signal handler may
   * safely do); the time loop looks at it on its history steps and then writes a
   * checkpoint, the summary and the log before it exits. A second signal more than 2 s
   * after the first ends the program at once (the default action), as without the
   * handler; one within 2 s is the same request delivered twice (`timeout`, batch
   * schedulers and `kill -- -PGID` signal the process and then its process group).
   */
  void
  install_stop_handlers();

  /** Raised by a signal or by request_stop(). */
  bool
  stop_requested();

  /** The same flag, raised by the program itself (the hidden --stop-after-steps hook). */
  void
  request_stop(int signal_number = 0);

  /** The signal that asked for the stop; 0: asked by the program. */
  int
  stop_signal();
} // namespace rc_fdem::checkpoint
