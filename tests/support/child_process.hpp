#pragma once
// A child process that keeps running while the test talks to it: its stderr is collected, the
// test waits for a line to appear (with a time bound), signals it and waits for its exit (killed
// with SIGKILL when the bound runs out, and always reaped by the destructor).

#include <chrono>
#include <optional>
#include <string>
#include <sys/types.h>
#include <vector>

namespace insoled::test {

class child_process {
 public:
  // argv[0] is the program path. stdout goes to `stdout_fd` when >= 0, else to /dev/null.
  explicit child_process(const std::vector<std::string>& argv, int stdout_fd = -1);
  ~child_process();
  child_process(const child_process&) = delete;
  child_process& operator=(const child_process&) = delete;

  // Reads stderr until it contains `needle` (true) or `timeout` passes or stderr closes (false).
  bool wait_for_stderr(const std::string& needle, std::chrono::milliseconds timeout);
  // The same, until stderr contains `needle` at least `times` times.
  bool wait_for_stderr(const std::string& needle, std::size_t times, std::chrono::milliseconds timeout);
  void signal(int signal_number) const;
  // The exit code (128 + signal when killed by one); SIGKILL and nullopt after `timeout`.
  std::optional<int> wait(std::chrono::milliseconds timeout);

  pid_t pid() const { return pid_; }
  const std::string& err() const { return err_; }

 private:
  void read_available(int timeout_ms);

  pid_t pid_ = -1;
  int err_fd_ = -1;
  std::string err_;
  bool reaped_ = false;
};

// The built `insoled` executable followed by `args`.
std::vector<std::string> insoled_argv(const std::vector<std::string>& args);

}  // namespace insoled::test
