#pragma once
// One HTTP connection (plain TCP): reads a request within the limits of http.* (header and body
// size, read timeout for the first request, idle timeout between keep-alive requests), answers
// it through the request_handler, one request at a time, and hands a stream upgrade over to a
// stream_session. Parse errors answer 400, 413 or 431 and close.
//
// Lifetime: shared_from_this() in every handler (STYLE habit 5). Threading: the socket's strand.

#include <boost/beast/core/flat_buffer.hpp>
#include <boost/beast/core/tcp_stream.hpp>
#include <boost/beast/http/parser.hpp>
#include <memory>
#include <optional>

#include "server/http/connection_limits.hpp"
#include "server/http/http_types.hpp"
#include "server/http/request_handler.hpp"
#include "server/http/stream_hub.hpp"

namespace insoled::server::http {

// What every session of one server shares. Lifetime: outlives every session (the server's).
struct session_context {
  const config::http_config& cfg;
  request_handler& handler;
  // The hub of each wearer, by position in the wearer list.
  std::vector<std::shared_ptr<stream_hub>> hubs;
};

class http_session : public std::enable_shared_from_this<http_session> {
 public:
  http_session(boost::asio::ip::tcp::socket&& socket, session_context& ctx, connection_ticket ticket);
  void run();

 private:
  void do_read();
  void on_read(boost::beast::error_code ec, std::size_t n);
  void send(response res);
  void on_write(bool close, boost::beast::error_code ec, std::size_t n);
  void upgrade(request req);
  void do_close();
  void fail(boost::beast::error_code ec, const char* what);

  boost::beast::tcp_stream stream_;
  boost::beast::flat_buffer buffer_;
  session_context& ctx_;
  connection_ticket ticket_;
  std::optional<beast_http::request_parser<beast_http::string_body>> parser_;
  std::shared_ptr<response> pending_;  // the response being written
  bool first_ = true;
};

}  // namespace insoled::server::http
