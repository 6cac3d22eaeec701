#pragma once
// One HTTP connection, plain TCP or TLS (the same code: the session is a template on its stream,
// instantiated for plain_stream and tls_stream): under TLS it first completes the handshake
// within http.read_timeout_s; then it reads a request within the limits of http.* (header and
// body size, read timeout for the first request, idle timeout between keep-alive requests),
// answers it through the request_handler, one request at a time, and hands a stream upgrade over
// to a stream_session on the same stream. Logins and password changes
// (request_handler::plan) run on the slow_worker; the session waits for their answer without
// holding its I/O thread. Parse errors answer 400, 413 or 431 and close; under TLS the close is
// a TLS shutdown, bounded by the read timeout.
//
// Lifetime: shared_from_this() in every handler (STYLE habit 5). Threading: the socket's strand.

#include <memory>
#include <optional>

#include <boost/beast/core/flat_buffer.hpp>
#include <boost/beast/core/tcp_stream.hpp>
#include <boost/beast/http/parser.hpp>
#include <boost/beast/ssl/ssl_stream.hpp>

#include "server/http/connection_limits.hpp"
#include "server/http/http_types.hpp"
#include "server/http/request_handler.hpp"
#include "server/http/slow_worker.hpp"
#include "server/http/stream_hub.hpp"

namespace insoled::server::http {

using plain_stream = boost::beast::tcp_stream;
using tls_stream = boost::beast::ssl_stream<boost::beast::tcp_stream>;

// What every session of one server shares. Lifetime: outlives every session (the server's).
struct session_context {
  const config::http_config& cfg;
  request_handler& handler;
  // The hub of each wearer, by position in the wearer list.
  std::vector<std::shared_ptr<stream_hub>> hubs;
  // Runs the requests request_handler::plan sends there; null: on the I/O thread.
  slow_worker* worker = nullptr;
};

template <class Stream>
class http_session : public std::enable_shared_from_this<http_session<Stream>> {
 public:
  http_session(Stream&& stream, session_context& ctx, connection_ticket ticket);
  void run();

 private:
  static constexpr bool tls = std::is_same_v<Stream, tls_stream>;

  void on_handshake(boost::beast::error_code ec);
  void do_read();
  void on_read(boost::beast::error_code ec, std::size_t n);
  void send(response res);
  void on_write(bool close, boost::beast::error_code ec, std::size_t n);
  void upgrade(request req);
  void handle_slow(request req, std::optional<login_body> login);
  void do_close();
  void fail(boost::beast::error_code ec, const char* what);

  Stream stream_;
  boost::beast::flat_buffer buffer_;
  session_context& ctx_;
  connection_ticket ticket_;
  std::optional<beast_http::request_parser<beast_http::string_body>> parser_;
  std::shared_ptr<response> pending_;  // the response being written
  bool first_ = true;
};

extern template class http_session<plain_stream>;
extern template class http_session<tls_stream>;

}  // namespace insoled::server::http
