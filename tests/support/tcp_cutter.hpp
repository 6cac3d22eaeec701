#pragma once
// A TCP forwarder on 127.0.0.1 that a test can cut and mend: it listens on its own port and
// relays every connection to `target_port`; cut() closes the listener and every relayed
// connection (a link that goes away), mend() listens again on the same port. For fault tests
// of a client's retries over real sockets.
//
// Threading: one accept thread and two relay threads per connection; cut(), mend() and the
// destructor from the test's thread, each bounded (sockets are shut down, threads joined).

#include <atomic>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace insoled::test {

class tcp_cutter {
 public:
  explicit tcp_cutter(std::uint16_t target_port);
  ~tcp_cutter();
  tcp_cutter(const tcp_cutter&) = delete;
  tcp_cutter& operator=(const tcp_cutter&) = delete;

  std::uint16_t port() const { return port_; }
  void cut();
  void mend();

 private:
  void listen_on(std::uint16_t port);
  void accept_loop(int listen_fd);

  std::uint16_t target_port_;
  std::uint16_t port_ = 0;
  int listen_fd_ = -1;
  std::thread acceptor_;
  std::mutex mutex_;
  std::vector<int> fds_;  // relayed sockets, both sides
  std::vector<std::thread> relays_;
};

}  // namespace insoled::test
