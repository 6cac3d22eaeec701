#include "server/uplink/host_lookup.hpp"

#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/address.hpp>

namespace insoled::server::uplink {

namespace asio = boost::asio;

// What a lookup's thread hands to resolve(); shared by both, so either may end first.
struct host_lookup::pending {
  std::mutex mutex;
  std::condition_variable answered;
  bool done = false;
  endpoints found;
  std::string error;  // empty: `found` holds the answer
};

host_lookup::host_lookup(std::string host, std::string service, lookup_fn lookup)
    : host_(std::move(host)), service_(std::move(service)), lookup_(std::move(lookup)) {}

host_lookup::endpoints host_lookup::system_lookup(const std::string& host, const std::string& service) {
  asio::io_context io(1);  // the synchronous resolve starts no thread of Asio's
  asio::ip::tcp::resolver resolver(io);
  return resolver.resolve(host, service);
}

std::optional<host_lookup::endpoints> host_lookup::resolve(std::chrono::steady_clock::time_point deadline) {
  boost::system::error_code ec;
  asio::ip::make_address(host_, ec);
  if (!ec) {  // a numeric address: nothing to look up, nothing that can hang
    asio::io_context io(1);
    asio::ip::tcp::resolver resolver(io);
    const auto found = resolver.resolve(host_, service_, asio::ip::resolver_base::numeric_host, ec);
    if (ec) throw std::runtime_error("cannot resolve " + host_ + ": " + ec.message());
    return found;
  }
  if (!pending_) {
    auto p = std::make_shared<pending>();
    std::thread([p, lookup = lookup_, host = host_, service = service_] {
      endpoints found;
      std::string error;
      try {
        found = lookup(host, service);
      } catch (const boost::system::system_error& e) {
        error = e.code().message();
      } catch (const std::exception& e) {
        error = e.what();
      }
      if (error.empty() && found.empty()) error = "no address";
      std::lock_guard lock(p->mutex);
      p->found = std::move(found);
      p->error = std::move(error);
      p->done = true;
      p->answered.notify_all();
    }).detach();
    pending_ = std::move(p);
  }
  const auto p = pending_;
  std::unique_lock lock(p->mutex);
  if (!p->answered.wait_until(lock, deadline, [&] { return p->done; })) return std::nullopt;
  pending_.reset();  // answered: the next resolve() looks the name up afresh
  if (!p->error.empty()) throw std::runtime_error("cannot resolve " + host_ + ": " + p->error);
  return p->found;
}

}  // namespace insoled::server::uplink
