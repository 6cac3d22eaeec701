#include "tests/support/child_process.hpp"

#include <cerrno>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

#include "tests/support/process.hpp"

namespace insoled::test {

child_process::child_process(const std::vector<std::string>& argv, int stdout_fd) {
  int err[2];
  if (::pipe2(err, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    const int null_fd = ::open("/dev/null", O_RDWR);
    ::dup2(null_fd, 0);
    ::dup2(stdout_fd >= 0 ? stdout_fd : null_fd, 1);
    ::dup2(err[1], 2);
    exec_or_exit(argv);
  }
  ::close(err[1]);
  err_fd_ = err[0];
  ::fcntl(err_fd_, F_SETFL, ::fcntl(err_fd_, F_GETFL) | O_NONBLOCK);
}

void child_process::read_available(int timeout_ms) {
  if (err_fd_ < 0) return;
  pollfd p{err_fd_, POLLIN, 0};
  if (::poll(&p, 1, timeout_ms) <= 0) return;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(err_fd_, buf, sizeof buf);
    if (n > 0) {
      err_.append(buf, static_cast<std::size_t>(n));
      continue;
    }
    if (n == 0 || errno != EAGAIN) {
      ::close(err_fd_);
      err_fd_ = -1;
    }
    return;
  }
}

bool child_process::wait_for_stderr(const std::string& needle, std::chrono::milliseconds timeout) {
  return wait_for_stderr(needle, 1, timeout);
}

bool child_process::wait_for_stderr(const std::string& needle, std::size_t times, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  const auto found = [&] {
    std::size_t n = 0;
    for (auto at = err_.find(needle); at != std::string::npos && n < times; at = err_.find(needle, at + 1)) ++n;
    return n >= times;
  };
  while (!found()) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0 || err_fd_ < 0) return false;
    read_available(static_cast<int>(left.count()));
  }
  return true;
}

void child_process::signal(int signal_number) const {
  if (!reaped_) ::kill(pid_, signal_number);
}

std::optional<int> child_process::wait(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  for (;;) {
    const pid_t r = ::waitpid(pid_, &status, WNOHANG);
    if (r == pid_) break;
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, &status, 0);
      reaped_ = true;
      read_available(0);
      return std::nullopt;
    }
    // Wait on the child's stderr (it closes at exit), at most 50 ms between exit checks.
    read_available(static_cast<int>(std::min<long>(left.count(), 50)));
  }
  reaped_ = true;
  read_available(0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

child_process::~child_process() {
  if (!reaped_) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
  if (err_fd_ >= 0) ::close(err_fd_);
}

std::vector<std::string> insoled_argv(const std::vector<std::string>& args) {
  std::vector<std::string> argv{INSOLED_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  return argv;
}

}  // namespace insoled::test
