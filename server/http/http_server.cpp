#include "server/http/http_server.hpp"

#include <stdexcept>

#include <boost/asio/post.hpp>
#include <boost/asio/strand.hpp>

#include "server/base/host_clock.hpp"
#include "server/base/log.hpp"
#include "server/http/stream_session.hpp"

namespace insoled::server::http {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;

http_server::http_server(const config::http_config& cfg, wearer_list wearers, access_gate* gate, std::string version,
                         double sample_period_s, hub_parts hub)
    : cfg_(cfg),
      wearers_(std::move(wearers)),
      io_(static_cast<int>(cfg.threads)),
      acceptor_(asio::make_strand(io_)),
      limits_(std::make_shared<connection_limits>(cfg.max_connections, cfg.max_connections_per_address)),
      handler_(
          cfg_, wearers_, gate, version, [] { return host_now_s(); }, hub),
      worker_(cfg.password_threads, cfg.password_queue),
      ctx_{cfg_, handler_, {}, &worker_} {
  if (cfg.tls_cert.empty() != cfg.tls_key.empty())
    throw std::runtime_error("http.tls.cert and http.tls.key must be set together");
  if (!cfg.tls_cert.empty()) tls_ = make_server_tls_context(cfg.tls_cert, cfg.tls_key);
  boost::system::error_code ec;
  const auto address = asio::ip::make_address(cfg.bind == "localhost" ? "127.0.0.1" : cfg.bind, ec);
  if (ec) throw std::runtime_error("http.bind " + cfg.bind + " is not an IP address: " + ec.message());
  if (!tls_ && !address.is_loopback()) {
    if (!cfg.allow_plain_remote)
      throw std::runtime_error("http.bind " + cfg.bind +
                               " is not a loopback address: without TLS (http.tls.cert, "
                               "http.tls.key) that needs http.allow_plain_remote=true");
    log(log_level::warning, "http: serving plain HTTP on ", cfg.bind,
        " (http.allow_plain_remote): logins, cookies and patient data cross the network unencrypted; "
        "set http.tls.cert and http.tls.key");
  }
  const tcp::endpoint ep(address, cfg.port);
  acceptor_.open(ep.protocol(), ec);
  if (!ec) acceptor_.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) acceptor_.bind(ep, ec);
  if (!ec) acceptor_.listen(asio::socket_base::max_listen_connections, ec);
  if (ec)
    throw std::runtime_error("cannot listen on " + cfg.bind + ":" + std::to_string(cfg.port) + ": " + ec.message());
  port_ = acceptor_.local_endpoint().port();
  for (const auto& w : wearers_)
    ctx_.hubs.push_back(std::make_shared<stream_hub>(io_.get_executor(), w, cfg_, sample_period_s));
}

http_server::~http_server() { stop(); }

void http_server::attach(const std::vector<status_board*>& boards) {
  for (std::size_t i = 0; i < boards.size() && i < ctx_.hubs.size(); ++i) ctx_.hubs[i]->attach(*boards[i]);
}

void http_server::start() {
  for (auto& h : ctx_.hubs) h->start();
  asio::post(acceptor_.get_executor(), [this] { do_accept(); });
  for (std::uint32_t i = 0; i < cfg_.threads; ++i) threads_.emplace_back([this] { io_.run(); });
}

void http_server::do_accept() {
  acceptor_.async_accept(asio::make_strand(io_), [this](boost::system::error_code ec, tcp::socket socket) {
    if (ec == asio::error::operation_aborted || !acceptor_.is_open()) return;
    if (!ec) {
      boost::system::error_code ep_ec;
      const auto remote = socket.remote_endpoint(ep_ec);
      if (!ep_ec) {
        auto ticket = limits_->admit(remote.address().to_string());
        if (ticket && tls_)
          std::make_shared<http_session<tls_stream>>(tls_stream(std::move(socket), *tls_), ctx_, std::move(*ticket))
              ->run();
        else if (ticket)
          std::make_shared<http_session<plain_stream>>(plain_stream(std::move(socket)), ctx_, std::move(*ticket))
              ->run();
        // else: over a limit; the socket closes as it goes out of scope
      }
    } else {
      log(log_level::warning, "http: accept: ", ec.message());
    }
    do_accept();
  });
}

std::size_t http_server::stream_clients() const {
  std::size_t n = 0;
  for (const auto& h : ctx_.hubs) n += h->clients();
  return n;
}

void http_server::stop() {
  if (stopped_) return;
  stopped_ = true;
  asio::post(acceptor_.get_executor(), [this] {
    boost::system::error_code ec;
    acceptor_.close(ec);
  });
  for (auto& h : ctx_.hubs) h->stop();
  worker_.stop();  // the running login ends (< 1 s); those waiting are dropped with their sessions
  io_.stop();
  for (auto& t : threads_) t.join();
  threads_.clear();
}

}  // namespace insoled::server::http
