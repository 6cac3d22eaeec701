#include "server/cli/stop_signals.hpp"

#include <cerrno>
#include <cstring>
#include <poll.h>
#include <stdexcept>
#include <sys/signalfd.h>
#include <unistd.h>

namespace insoled::server::cli {

namespace {

sigset_t stop_set() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

}  // namespace

stop_signals::stop_signals() {
  const sigset_t set = stop_set();
  if (const int rc = ::pthread_sigmask(SIG_BLOCK, &set, &saved_mask_); rc != 0)
    throw std::runtime_error(std::string("cannot block SIGINT and SIGTERM: ") + std::strerror(rc));
  fd_ = ::signalfd(-1, &set, SFD_NONBLOCK | SFD_CLOEXEC);
  if (fd_ < 0) {
    const int e = errno;
    ::pthread_sigmask(SIG_SETMASK, &saved_mask_, nullptr);
    throw std::runtime_error(std::string("cannot open a signalfd: ") + std::strerror(e));
  }
}

stop_signals::~stop_signals() {
  ::close(fd_);
  ::pthread_sigmask(SIG_SETMASK, &saved_mask_, nullptr);
}

bool stop_signals::requested() {
  if (stopped_) return true;
  signalfd_siginfo info;
  while (::read(fd_, &info, sizeof info) == static_cast<ssize_t>(sizeof info)) stopped_ = true;
  return stopped_;
}

stop_signals::wake stop_signals::wait(int fd, short events,
                                      std::optional<std::chrono::steady_clock::time_point> deadline) {
  using namespace std::chrono;
  for (;;) {
    if (requested()) return wake::stop;
    pollfd fds[2] = {{fd_, POLLIN, 0}, {fd, events, 0}};
    int timeout_ms = -1;
    if (deadline) {
      const auto left = *deadline - steady_clock::now();
      if (left <= steady_clock::duration::zero()) return wake::timeout;
      // Rounded up: waking a little late keeps the pace, waking early would spin.
      timeout_ms = static_cast<int>(ceil<milliseconds>(left).count());
    }
    const int n = ::poll(fds, fd >= 0 ? 2 : 1, timeout_ms);
    if (n < 0 && errno != EINTR) throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
    if (n <= 0) continue;               // EINTR (another signal) or the timeout: the loop decides
    if (fds[0].revents != 0) continue;  // a stop: requested() reads it
    if (fd >= 0 && fds[1].revents != 0) return wake::ready;
  }
}

}  // namespace insoled::server::cli
