#pragma once
// A listening TCP socket on 127.0.0.1 at an ephemeral port, for the tests that play a Bluetooth
// bridge or any other peer of a process under test. Closed by the destructor.

#include <arpa/inet.h>
#include <cstdint>
#include <netinet/in.h>
#include <poll.h>
#include <stdexcept>
#include <sys/socket.h>
#include <unistd.h>

namespace insoled::test {

struct tcp_listener {
  int fd = -1;
  std::uint16_t port = 0;
  // `rcvbuf_bytes` > 0: the receive buffer the accepted connections inherit (SO_RCVBUF; the kernel
  // doubles it), so that a peer that does not read fills it soon.
  explicit tcp_listener(int rcvbuf_bytes = 0) {
    fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd >= 0 && rcvbuf_bytes > 0) ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &rcvbuf_bytes, sizeof rcvbuf_bytes);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(fd, 4) != 0 ||
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0)
      throw std::runtime_error("cannot listen on 127.0.0.1");
    port = ntohs(a.sin_port);
  }
  ~tcp_listener() { ::close(fd); }
  tcp_listener(const tcp_listener&) = delete;
  tcp_listener& operator=(const tcp_listener&) = delete;
  // The next connection, waiting at most `timeout_ms` (-1 when none came).
  int accept_one(int timeout_ms = 10000) const {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) != 1) return -1;
    return ::accept4(fd, nullptr, nullptr, SOCK_CLOEXEC);
  }
};

}  // namespace insoled::test
