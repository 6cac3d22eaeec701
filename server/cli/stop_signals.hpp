#pragma once
// SIGINT and SIGTERM for a single-threaded command loop, as something to wait on. While a
// stop_signals lives, both signals are blocked and queue on a signalfd; the loop sleeps and waits
// for its output only through wait(), which also returns on a stop. A stop that arrives at any
// moment (mid-write, between a check and a sleep) is therefore seen at the next wait(), never lost
// and never left behind a blocked call. Linux (signalfd, ppoll); not for threaded programs, whose
// other threads would still take the signals.

#include <chrono>
#include <optional>
#include <signal.h>

namespace insoled::server::cli {

class stop_signals {
 public:
  // Blocks SIGINT and SIGTERM for this thread. Throws std::runtime_error when it cannot.
  stop_signals();
  // Restores the signal mask of before (a stop still queued is then delivered as usual).
  ~stop_signals();
  stop_signals(const stop_signals&) = delete;
  stop_signals& operator=(const stop_signals&) = delete;

  // True once SIGINT or SIGTERM has arrived (sticky). Never blocks.
  bool requested();

  enum class wake { ready, timeout, stop };
  // Waits until `fd` is ready for `events` (poll(2) bits; fd < 0 waits on nothing), `deadline`
  // passes (none: no time limit) or a stop arrives, whichever is first; a stop wins a tie.
  // `ready` includes POLLERR/POLLHUP on `fd`: the caller's next I/O call reports them.
  wake wait(int fd, short events, std::optional<std::chrono::steady_clock::time_point> deadline);

 private:
  int fd_ = -1;
  bool stopped_ = false;
  sigset_t saved_mask_{};
};

}  // namespace insoled::server::cli
