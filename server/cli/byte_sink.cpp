#include "server/cli/byte_sink.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <stdexcept>
#include <sys/socket.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

namespace insoled::server::cli {

namespace {

[[noreturn]] void fail(const std::string& what) { throw std::runtime_error(what + ": " + std::strerror(errno)); }

// Adds O_NONBLOCK; returns the flags of before.
int make_non_blocking(int fd, const std::string& kind) {
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags < 0 || ::fcntl(fd, F_SETFL, flags | O_NONBLOCK) < 0) fail("cannot make " + kind + " non-blocking");
  return flags;
}

int connect_tcp(const std::string& host_port) {
  const auto colon = host_port.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == host_port.size())
    throw std::runtime_error("expected tcp://HOST:PORT, got tcp://" + host_port);
  const std::string host = host_port.substr(0, colon), port = host_port.substr(colon + 1);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* res = nullptr;
  if (int rc = ::getaddrinfo(host.c_str(), port.c_str(), &hints, &res); rc != 0)
    throw std::runtime_error("cannot resolve " + host_port + ": " + ::gai_strerror(rc));
  int fd = -1;
  int saved = 0;
  for (auto* a = res; a; a = a->ai_next) {
    fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) continue;
    if (::connect(fd, a->ai_addr, a->ai_addrlen) == 0) break;
    saved = errno;
    ::close(fd);
    fd = -1;
  }
  ::freeaddrinfo(res);
  if (fd < 0) {
    errno = saved;
    fail("cannot connect to " + host_port);
  }
  return fd;
}

}  // namespace

byte_sink::byte_sink(const std::string& target) {
  if (target == "-") {
    fd_ = STDOUT_FILENO;
    owned_ = false;
    kind_ = "stdout";
    stdout_flags_ = make_non_blocking(fd_, kind_);
    return;
  }
  if (target.rfind("tcp://", 0) == 0) {
    fd_ = connect_tcp(target.substr(6));
    kind_ = "tcp";
    make_non_blocking(fd_, kind_);
    return;
  }
  struct stat st {};
  if (::stat(target.c_str(), &st) == 0 && S_ISCHR(st.st_mode)) {
    fd_ = ::open(target.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (fd_ < 0) fail("cannot open " + target);
    kind_ = ::isatty(fd_) ? "tty" : "device";
    if (kind_ == "tty") {
      termios t{};
      if (::tcgetattr(fd_, &t) == 0) {
        ::cfmakeraw(&t);
        ::cfsetospeed(&t, B115200);
        ::cfsetispeed(&t, B115200);
        ::tcsetattr(fd_, TCSANOW, &t);
      }
    }
    make_non_blocking(fd_, kind_);
    return;
  }
  const bool fifo = ::stat(target.c_str(), &st) == 0 && S_ISFIFO(st.st_mode);
  fd_ = ::open(target.c_str(), O_WRONLY | O_CLOEXEC | (fifo ? 0 : O_CREAT | O_TRUNC), 0644);
  if (fd_ < 0) fail("cannot open " + target);
  kind_ = "file";
  make_non_blocking(fd_, kind_);  // a FIFO's reader may stall; a regular file ignores the flag
}

byte_sink::~byte_sink() {
  if (owned_ && fd_ >= 0) ::close(fd_);
  if (stdout_flags_ >= 0) ::fcntl(STDOUT_FILENO, F_SETFL, stdout_flags_);
}

byte_sink::result byte_sink::write_all(std::string_view bytes, stop_signals& stops) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n >= 0) {
      bytes.remove_prefix(static_cast<std::size_t>(n));
      continue;
    }
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) {
      if (stops.wait(fd_, POLLOUT, std::nullopt) == stop_signals::wake::stop) return result::interrupted;
      continue;
    }
    if (errno == EPIPE || errno == ECONNRESET) return result::closed;
    fail("write to " + kind_);
  }
  return result::ok;
}

}  // namespace insoled::server::cli
