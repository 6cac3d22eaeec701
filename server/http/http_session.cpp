#include "server/http/http_session.hpp"

#include <boost/asio/dispatch.hpp>
#include <boost/beast/core/bind_handler.hpp>
#include <boost/beast/http/error.hpp>
#include <boost/beast/http/read.hpp>
#include <boost/beast/http/write.hpp>
#include <boost/beast/websocket/rfc6455.hpp>

#include "server/http/stream_session.hpp"
#include "server/log.hpp"

namespace insoled::server::http {

namespace beast = boost::beast;

namespace {

std::chrono::steady_clock::duration seconds(double s) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(s));
}

// A minimal request to answer a request that could not be parsed.
request bare_request() {
  request r;
  r.version(11);
  r.keep_alive(false);
  return r;
}

}  // namespace

http_session::http_session(boost::asio::ip::tcp::socket&& socket, session_context& ctx, connection_ticket ticket)
    : stream_(std::move(socket)), ctx_(ctx), ticket_(std::move(ticket)) {}

void http_session::fail(beast::error_code ec, const char* what) {
  if (ec == boost::asio::error::operation_aborted || ec == beast::http::error::end_of_stream ||
      ec == beast::error::timeout || ec == boost::asio::error::eof)
    return;
  log(log_level::debug, "http: ", what, ": ", ec.message());
}

void http_session::run() {
  boost::asio::dispatch(stream_.get_executor(), beast::bind_front_handler(&http_session::do_read, shared_from_this()));
}

void http_session::do_read() {
  parser_.emplace();
  parser_->header_limit(ctx_.cfg.max_header_bytes);
  parser_->body_limit(ctx_.cfg.max_body_bytes);
  stream_.expires_after(seconds(first_ ? ctx_.cfg.read_timeout_s : ctx_.cfg.idle_timeout_s));
  first_ = false;
  beast_http::async_read(stream_, buffer_, *parser_, beast::bind_front_handler(&http_session::on_read, shared_from_this()));
}

void http_session::on_read(beast::error_code ec, std::size_t) {
  if (ec == beast_http::error::end_of_stream) return do_close();
  if (ec == beast_http::error::header_limit)
    return send(make_error(bare_request(), beast_http::status::request_header_fields_too_large, "headers_too_large",
                           "the request headers exceed " + std::to_string(ctx_.cfg.max_header_bytes) + " bytes"));
  if (ec == beast_http::error::body_limit)
    return send(make_error(bare_request(), beast_http::status::payload_too_large, "body_too_large",
                           "the request body exceeds " + std::to_string(ctx_.cfg.max_body_bytes) + " bytes"));
  if (ec && ec.category() == beast_http::make_error_code(beast_http::error::bad_target).category())
    return send(make_error(bare_request(), beast_http::status::bad_request, "bad_request", "malformed request: " + ec.message()));
  if (ec) return fail(ec, "read");
  if (beast::websocket::is_upgrade(parser_->get())) {
    if (request_handler::is_stream_target(parser_->get().target())) return upgrade(parser_->release());
    auto req = parser_->release();
    return send(make_error(req, beast_http::status::not_found, "not_found", "WebSocket only at /api/v1/wearers/{id}/stream"));
  }
  const std::string remote = ticket_.address();
  send(ctx_.handler.handle(parser_->get(), remote));
}

void http_session::send(response res) {
  const bool close = res.need_eof();
  pending_ = std::make_shared<response>(std::move(res));
  stream_.expires_after(seconds(ctx_.cfg.read_timeout_s));
  beast_http::async_write(stream_, *pending_,
                          beast::bind_front_handler(&http_session::on_write, shared_from_this(), close));
}

void http_session::on_write(bool close, beast::error_code ec, std::size_t) {
  if (ec) return fail(ec, "write");
  pending_.reset();
  if (close) return do_close();
  do_read();
}

void http_session::upgrade(request req) {
  auto grant = ctx_.handler.authorize_stream(req, ticket_.address());
  if (auto* refused = std::get_if<response>(&grant)) {
    refused->keep_alive(false);
    return send(std::move(*refused));
  }
  const auto& g = std::get<stream_grant>(grant);
  std::shared_ptr<stream_hub> hub;
  std::size_t total = 0;
  for (const auto& h : ctx_.hubs) {
    total += h->clients();
    if (&h->wearer() == g.wearer) hub = h;
  }
  if (!hub || total >= ctx_.cfg.max_stream_clients) {
    auto res = make_error(req, beast_http::status::service_unavailable, "too_many_clients",
                          "the stream has its maximum of " + std::to_string(ctx_.cfg.max_stream_clients) + " clients");
    res.set(beast_http::field::retry_after, "5");
    res.keep_alive(false);
    return send(std::move(res));
  }
  std::make_shared<stream_session>(std::move(stream_), std::move(hub), ctx_.cfg, std::move(ticket_))->run(std::move(req));
}

void http_session::do_close() {
  beast::error_code ec;
  stream_.socket().shutdown(boost::asio::ip::tcp::socket::shutdown_send, ec);
}

}  // namespace insoled::server::http
