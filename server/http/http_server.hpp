#pragma once
// The clinicians' server inside `insoled run`: an acceptor on http.bind:http.port, its own I/O
// thread(s) (http.threads) beside the link's strand, the REST API, the live stream of each
// wearer and the dashboard's files.
//
// Threading: construct, attach() and start() on the daemon's thread before the link starts;
// stop() from that thread, bounded (the I/O threads are stopped and joined). Lifetime: the
// wearers' status boards and stores and the gate must outlive the server.

#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>

#include "config/daemon_config.hpp"
#include "server/http/access_gate.hpp"
#include "server/http/connection_limits.hpp"
#include "server/http/http_session.hpp"
#include "server/http/request_handler.hpp"
#include "server/http/tls_context.hpp"
#include "server/http/wearer_view.hpp"

namespace insoled::server::http {

class http_server {
 public:
  // Binds at once; with http.tls.cert and http.tls.key set serves HTTPS and WSS (tls_context.hpp),
  // else plain HTTP, warning at every start when that is on a non-loopback address
  // (http.allow_plain_remote). Throws std::runtime_error (one line; tls_error for the TLS files)
  // when the address cannot be bound or the certificate and key cannot be used.
  // `sample_period_s`: of the samples the status boards publish (0.01 at 100 Hz).
  // `hub`: the clinic hub's store and ingest (request_handler.hpp); empty at home.
  http_server(const config::http_config& cfg, wearer_list wearers, access_gate* gate, std::string version,
              double sample_period_s, hub_parts hub = {});
  ~http_server();  // stops

  // Subscribes each wearer's stream to its status board. REQUIRES: before the link starts;
  // `boards[i]` belongs to wearers[i].
  void attach(const std::vector<status_board*>& boards);
  void start();
  void stop();

  std::uint16_t port() const { return port_; }
  bool tls() const { return tls_ != nullptr; }
  // Stream clients registered with the hubs now (any thread).
  std::size_t stream_clients() const;
  // Logins and password changes waiting or running (any thread).
  std::size_t slow_requests() const { return worker_.load(); }
  const wearer_list& wearers() const { return wearers_; }

 private:
  void do_accept();

  config::http_config cfg_;
  wearer_list wearers_;
  boost::asio::io_context io_;
  boost::asio::ip::tcp::acceptor acceptor_;
  std::shared_ptr<connection_limits> limits_;
  request_handler handler_;
  slow_worker worker_;  // logins and password changes
  session_context ctx_;
  std::uint16_t port_ = 0;
  std::vector<std::thread> threads_;
  bool stopped_ = false;
  std::shared_ptr<boost::asio::ssl::context> tls_;  // null: plain HTTP
};

}  // namespace insoled::server::http
