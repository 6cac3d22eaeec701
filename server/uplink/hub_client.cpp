#include "server/uplink/hub_client.hpp"

#include <sstream>
#include <stdexcept>

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/http.hpp>

#include "server/http/tls_context.hpp"

namespace insoled::server::uplink {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace bhttp = boost::beast::http;

namespace {

constexpr std::size_t max_answer_bytes = 1024 * 1024;

// Runs the asynchronous operation `start` (given a completion handler) to its end on `io`; the
// stream's expiry (tcp_stream::expires_at) bounds it.
template <class Start>
beast::error_code run(asio::io_context& io, Start start) {
  beast::error_code result = asio::error::would_block;
  start([&](beast::error_code ec, auto&&...) { result = ec; });
  io.restart();
  io.run();
  return result;
}

}  // namespace

hub_client::hub_client(hub_url url, const std::string& ca_file, double timeout_s)
    : url_(std::move(url)),
      where_(url_.host + ":" + std::to_string(url_.port)),
      timeout_s_(timeout_s),
      timeout_(std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(timeout_s))),
      lookup_(url_.host, std::to_string(url_.port)),
      io_(1) {
  if (url_.tls) tls_ = http::make_client_tls_context(ca_file);
}

hub_client::~hub_client() { close(); }

beast::tcp_stream& hub_client::tcp() { return secure_ ? secure_->next_layer() : *plain_; }

void hub_client::close() {
  beast::error_code ec;
  if (plain_ || secure_) tcp().socket().close(ec);
  secure_.reset();
  plain_.reset();
  buffer_.clear();
}

void hub_client::connect(clock::time_point deadline) {
  close();
  const auto endpoints = lookup_.resolve(deadline);
  if (!endpoints) {
    std::ostringstream why;
    why << "cannot resolve " << url_.host << ": the lookup timed out (no answer from the system resolver within "
        << "uplink.timeout_s, " << timeout_s_ << " s)";
    throw std::runtime_error(why.str());
  }
  beast::error_code ec;
  if (tls_)
    secure_.emplace(io_, *tls_);
  else
    plain_.emplace(io_);
  tcp().expires_at(deadline);
  ec = run(io_, [&](auto handler) { tcp().async_connect(*endpoints, handler); });
  if (ec) {
    close();
    throw std::runtime_error("cannot connect to " + where_ + ": " +
                             (ec == beast::error::timeout ? std::string("timed out") : ec.message()));
  }
  tcp().socket().set_option(asio::ip::tcp::no_delay(true), ec);
  if (!secure_) return;
  try {
    http::verify_peer_name(secure_->native_handle(), url_.host);
  } catch (...) {
    close();
    throw;
  }
  ec = run(io_, [&](auto handler) { secure_->async_handshake(asio::ssl::stream_base::client, handler); });
  if (ec) {
    const auto why = http::handshake_failure(secure_->native_handle(),
                                             ec == beast::error::timeout ? std::string("timed out") : ec.message());
    close();
    throw std::runtime_error("the TLS handshake with " + where_ + " failed: " + why);
  }
}

template <class Stream>
post_result hub_client::exchange(Stream& s, const std::string& path, const std::string& bearer_token,
                                 const std::string& body, clock::time_point deadline, bool& keep_open) {
  bhttp::request<bhttp::string_body> req(bhttp::verb::post, url_.prefix + path, 11);
  req.set(bhttp::field::host, where_);
  req.set(bhttp::field::authorization, "Bearer " + bearer_token);
  req.set(bhttp::field::content_type, "application/json");
  req.set(bhttp::field::user_agent, "insoled-uplink");
  req.keep_alive(true);
  req.body() = body;
  req.prepare_payload();
  tcp().expires_at(deadline);
  auto ec = run(io_, [&](auto handler) { bhttp::async_write(s, req, handler); });
  if (ec) throw beast::system_error(ec);
  bhttp::response_parser<bhttp::string_body> parser;
  parser.body_limit(max_answer_bytes);
  ec = run(io_, [&](auto handler) { bhttp::async_read(s, buffer_, parser, handler); });
  if (ec) throw beast::system_error(ec);
  keep_open = parser.get().keep_alive();
  return {parser.get().result_int(), parser.get().body()};
}

post_result hub_client::post_json(const std::string& path, const std::string& bearer_token, const std::string& body) {
  const auto deadline = clock::now() + timeout_;
  for (int attempt = 0;; ++attempt) {
    const bool reused = plain_ || secure_;
    if (!reused) connect(deadline);
    try {
      bool keep_open = false;
      auto r = secure_ ? exchange(*secure_, path, bearer_token, body, deadline, keep_open)
                       : exchange(*plain_, path, bearer_token, body, deadline, keep_open);
      if (!keep_open) close();
      return r;
    } catch (const beast::system_error& e) {
      close();
      const auto ec = e.code();
      // A kept connection the hub has closed meanwhile: once more on a new one.
      if (reused && attempt == 0 && ec != beast::error::timeout) continue;
      if (ec == beast::error::timeout) throw std::runtime_error("the hub at " + where_ + " did not answer in time");
      if (ec == bhttp::error::body_limit) throw std::runtime_error("the hub's answer is larger than 1 MiB");
      throw std::runtime_error("no answer from the hub at " + where_ + ": " + ec.message());
    }
  }
}

}  // namespace insoled::server::uplink
