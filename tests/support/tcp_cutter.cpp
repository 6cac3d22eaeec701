#include "tests/support/tcp_cutter.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <stdexcept>
#include <sys/socket.h>
#include <unistd.h>

namespace insoled::test {

namespace {

sockaddr_in loopback(std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(port);
  return a;
}

void relay(int from, int to) {
  char buf[16384];
  for (;;) {
    const ssize_t n = ::read(from, buf, sizeof buf);
    if (n <= 0) break;
    ssize_t off = 0;
    while (off < n) {
      const ssize_t w = ::write(to, buf + off, static_cast<std::size_t>(n - off));
      if (w <= 0) return;
      off += w;
    }
  }
  ::shutdown(to, SHUT_WR);
}

}  // namespace

tcp_cutter::tcp_cutter(std::uint16_t target_port) : target_port_(target_port) { listen_on(0); }

tcp_cutter::~tcp_cutter() { cut(); }

void tcp_cutter::listen_on(std::uint16_t port) {
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  const int one = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  auto a = loopback(port);
  socklen_t len = sizeof a;
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(listen_fd_, 64) != 0 ||
      ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0)
    throw std::runtime_error("tcp_cutter: cannot listen on 127.0.0.1:" + std::to_string(port));
  port_ = ntohs(a.sin_port);
  acceptor_ = std::thread([this, fd = listen_fd_] { accept_loop(fd); });
}

void tcp_cutter::accept_loop(int listen_fd) {
  for (;;) {
    const int client = ::accept4(listen_fd, nullptr, nullptr, SOCK_CLOEXEC);
    if (client < 0) return;  // shut down by cut()
    const int server = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    const auto a = loopback(target_port_);
    if (::connect(server, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
      ::close(client);
      ::close(server);
      continue;
    }
    std::lock_guard lock(mutex_);
    fds_.push_back(client);
    fds_.push_back(server);
    relays_.emplace_back(relay, client, server);
    relays_.emplace_back(relay, server, client);
  }
}

void tcp_cutter::cut() {
  if (listen_fd_ >= 0) {
    ::shutdown(listen_fd_, SHUT_RDWR);
    if (acceptor_.joinable()) acceptor_.join();
    ::close(listen_fd_);
    listen_fd_ = -1;
  }
  std::vector<std::thread> relays;
  std::vector<int> fds;
  {
    std::lock_guard lock(mutex_);
    relays.swap(relays_);
    fds.swap(fds_);
  }
  for (int fd : fds) ::shutdown(fd, SHUT_RDWR);
  for (auto& t : relays) t.join();
  for (int fd : fds) ::close(fd);
}

void tcp_cutter::mend() {
  if (listen_fd_ < 0) listen_on(port_);
}

}  // namespace insoled::test
