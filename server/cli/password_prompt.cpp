#include "server/cli/password_prompt.hpp"

#include <iostream>
#include <stdexcept>
#include <termios.h>
#include <unistd.h>

namespace insoled::server::cli {

namespace {

std::string read_line() {
  std::string line;
  if (!std::getline(std::cin, line)) throw std::runtime_error("no password: standard input ended");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return line;
}

// Echo off for the scope (restored on every path out).
class echo_off {
 public:
  echo_off() {
    if (::tcgetattr(STDIN_FILENO, &saved_) != 0) return;
    termios quiet = saved_;
    quiet.c_lflag &= static_cast<tcflag_t>(~ECHO);
    quiet.c_lflag |= ECHONL;
    active_ = ::tcsetattr(STDIN_FILENO, TCSAFLUSH, &quiet) == 0;
  }
  ~echo_off() {
    if (active_) ::tcsetattr(STDIN_FILENO, TCSAFLUSH, &saved_);
  }
  echo_off(const echo_off&) = delete;
  echo_off& operator=(const echo_off&) = delete;

 private:
  termios saved_{};
  bool active_ = false;
};

}  // namespace

std::string read_new_password(const std::string& prompt) {
  if (::isatty(STDIN_FILENO) != 1) return read_line();
  echo_off quiet;
  std::cerr << prompt << ": " << std::flush;
  std::string first = read_line();
  std::cerr << "again: " << std::flush;
  if (read_line() != first) throw std::runtime_error("the two passwords differ");
  return first;
}

}  // namespace insoled::server::cli
