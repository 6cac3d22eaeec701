#pragma once
// One host name looked up by the system resolver within a deadline (hub_client's connect).
//
// The resolver (getaddrinfo: /etc/hosts, then DNS as nsswitch.conf says) has timeouts of its own
// (resolv.conf: 5 s per name server and try, 2 tries, by default), which can exceed the uplink's
// uplink.timeout_s. getaddrinfo cannot be interrupted: Asio's async_resolve runs it on a private
// thread whose cancel() only stops a lookup not yet begun, and waits for one under way (so does
// the destruction of its io_context). So each lookup runs on a thread of its own, which resolve()
// stops waiting for at the deadline. At most one runs per host_lookup: a lookup still under way
// at the next resolve() is waited for again (its answer taken if it comes in time), never
// started twice, so a hung resolver costs one thread, not one per retry. A numeric address is
// taken at once on the caller's thread, with no lookup.
//
// Threading: resolve() from one thread at a time. Lifetime: a lookup's thread holds its own state
// and ends when getaddrinfo returns; destroying the host_lookup never waits for it.
// Errors: resolve() throws std::runtime_error "cannot resolve HOST: why" (the resolver's answer)
// and answers nullopt when the deadline passed first.

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <boost/asio/ip/tcp.hpp>

namespace insoled::server::uplink {

class host_lookup {
 public:
  using endpoints = boost::asio::ip::tcp::resolver::results_type;
  // A blocking lookup; throws boost::system::system_error (or any std::exception) when it fails.
  using lookup_fn = std::function<endpoints(const std::string& host, const std::string& service)>;

  // `lookup`: the system resolver (system_lookup) unless a test puts one in its place (a resolver
  // that hangs cannot be made on 127.0.0.1 alone: it would need a name server of the test's own).
  host_lookup(std::string host, std::string service, lookup_fn lookup = system_lookup);

  // The host's endpoints, or nullopt when `deadline` passed before the resolver answered.
  std::optional<endpoints> resolve(std::chrono::steady_clock::time_point deadline);

  // getaddrinfo through Asio's synchronous resolve, on the calling thread.
  static endpoints system_lookup(const std::string& host, const std::string& service);

 private:
  struct pending;
  std::string host_;
  std::string service_;
  lookup_fn lookup_;
  std::shared_ptr<pending> pending_;  // the lookup under way, null when none is
};

}  // namespace insoled::server::uplink
