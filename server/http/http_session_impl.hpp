#pragma once
// The template code of http_session<Stream> (http_session.hpp), included only by the two files that
// instantiate it, http_session_plain.cpp and http_session_tls.cpp: one per stream, so that the two
// instantiations (Beast's heaviest code, minutes each under the sanitizers) compile in parallel.

#include <boost/asio/dispatch.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/ssl/error.hpp>
#include <boost/beast/core/bind_handler.hpp>
#include <boost/beast/http/error.hpp>
#include <boost/beast/http/read.hpp>
#include <boost/beast/http/write.hpp>
#include <boost/beast/websocket/rfc6455.hpp>

#include "core/base/steady_duration.hpp"
#include "server/base/log.hpp"
#include "server/http/http_session.hpp"
#include "server/http/stream_session.hpp"

namespace insoled::server::http {

namespace beast = boost::beast;

namespace http_session_detail {

// A minimal request to answer a request that could not be parsed.
inline request bare_request() {
  request r;
  r.version(11);
  r.keep_alive(false);
  return r;
}

}  // namespace http_session_detail

template <class Stream>
http_session<Stream>::http_session(Stream&& stream, session_context& ctx, connection_ticket ticket)
    : stream_(std::move(stream)), ctx_(ctx), ticket_(std::move(ticket)) {}

template <class Stream>
void http_session<Stream>::fail(beast::error_code ec, const char* what) {
  if (ec == boost::asio::error::operation_aborted || ec == beast::http::error::end_of_stream ||
      ec == beast::error::timeout || ec == boost::asio::error::eof || ec == boost::asio::ssl::error::stream_truncated)
    return;
  log(log_level::debug, "http: ", what, ": ", ec.message());
}

template <class Stream>
void http_session<Stream>::run() {
  auto self = this->shared_from_this();
  if constexpr (tls) {
    boost::asio::dispatch(stream_.get_executor(), [self] {
      beast::get_lowest_layer(self->stream_).expires_after(core::steady_duration(self->ctx_.cfg.read_timeout_s));
      self->stream_.async_handshake(boost::asio::ssl::stream_base::server,
                                    beast::bind_front_handler(&http_session::on_handshake, self));
    });
  } else {
    boost::asio::dispatch(stream_.get_executor(), beast::bind_front_handler(&http_session::do_read, self));
  }
}

template <class Stream>
void http_session<Stream>::on_handshake(beast::error_code ec) {
  if (ec) return fail(ec, "TLS handshake");  // the stream closes with the session
  do_read();
}

template <class Stream>
void http_session<Stream>::do_read() {
  parser_.emplace();
  parser_->header_limit(ctx_.cfg.max_header_bytes);
  parser_->body_limit(ctx_.cfg.max_body_bytes);
  beast::get_lowest_layer(stream_).expires_after(
      core::steady_duration(first_ ? ctx_.cfg.read_timeout_s : ctx_.cfg.idle_timeout_s));
  first_ = false;
  beast_http::async_read(stream_, buffer_, *parser_,
                         beast::bind_front_handler(&http_session::on_read, this->shared_from_this()));
}

template <class Stream>
void http_session<Stream>::on_read(beast::error_code ec, std::size_t) {
  if (ec == beast_http::error::end_of_stream) return do_close();
  if (ec == beast_http::error::header_limit)
    return send(make_error(http_session_detail::bare_request(), beast_http::status::request_header_fields_too_large,
                           "headers_too_large",
                           "the request headers exceed " + std::to_string(ctx_.cfg.max_header_bytes) + " bytes"));
  if (ec == beast_http::error::body_limit)
    return send(make_error(http_session_detail::bare_request(), beast_http::status::payload_too_large, "body_too_large",
                           "the request body exceeds " + std::to_string(ctx_.cfg.max_body_bytes) + " bytes"));
  if (ec && ec.category() == beast_http::make_error_code(beast_http::error::bad_target).category())
    return send(make_error(http_session_detail::bare_request(), beast_http::status::bad_request, "bad_request",
                           "malformed request: " + ec.message()));
  if (ec) return fail(ec, "read");
  if (beast::websocket::is_upgrade(parser_->get())) {
    if (request_handler::is_stream_target(parser_->get().target())) return upgrade(parser_->release());
    auto req = parser_->release();
    return send(
        make_error(req, beast_http::status::not_found, "not_found", "WebSocket only at /api/v1/wearers/{id}/stream"));
  }
  const std::string remote = ticket_.address();
  auto plan = ctx_.handler.plan(parser_->get(), remote);
  if (ctx_.worker && plan.needs_worker) return handle_slow(parser_->release(), std::move(plan.login));
  send(ctx_.handler.handle(parser_->get(), remote, plan.login ? &*plan.login : nullptr));
}

template <class Stream>
void http_session<Stream>::handle_slow(request req, std::optional<login_body> login) {
  // The job holds the session; its answer comes back to the session's strand. Nothing else is
  // read from this connection meanwhile (one request at a time).
  auto job = [self = this->shared_from_this(), req = std::make_shared<request>(std::move(req)),
              login = std::move(login), remote = ticket_.address()] {
    auto res = std::make_shared<response>(self->ctx_.handler.handle(*req, remote, login ? &*login : nullptr));
    boost::asio::post(self->stream_.get_executor(), [self, res] { self->send(std::move(*res)); });
  };
  if (ctx_.worker->submit(std::move(job))) return;
  auto res = make_error(http_session_detail::bare_request(), beast_http::status::service_unavailable, "busy",
                        "too many logins and password changes at once; try again shortly");
  res.set(beast_http::field::retry_after, "1");
  send(std::move(res));
}

template <class Stream>
void http_session<Stream>::send(response res) {
  const bool close = res.need_eof();
  pending_ = std::make_shared<response>(std::move(res));
  beast::get_lowest_layer(stream_).expires_after(core::steady_duration(ctx_.cfg.read_timeout_s));
  beast_http::async_write(stream_, *pending_,
                          beast::bind_front_handler(&http_session::on_write, this->shared_from_this(), close));
}

template <class Stream>
void http_session<Stream>::on_write(bool close, beast::error_code ec, std::size_t) {
  if (ec) return fail(ec, "write");
  pending_.reset();
  if (close) return do_close();
  do_read();
}

template <class Stream>
void http_session<Stream>::upgrade(request req) {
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
  std::make_shared<stream_session<Stream>>(std::move(stream_), std::move(hub), ctx_.cfg, std::move(ticket_))
      ->run(std::move(req));
}

template <class Stream>
void http_session<Stream>::do_close() {
  if constexpr (tls) {
    beast::get_lowest_layer(stream_).expires_after(core::steady_duration(ctx_.cfg.read_timeout_s));
    stream_.async_shutdown([self = this->shared_from_this()](beast::error_code ec) {
      if (ec) self->fail(ec, "TLS shutdown");
      beast::error_code ignored;
      beast::get_lowest_layer(self->stream_).socket().shutdown(boost::asio::ip::tcp::socket::shutdown_send, ignored);
    });
  } else {
    beast::error_code ec;
    stream_.socket().shutdown(boost::asio::ip::tcp::socket::shutdown_send, ec);
  }
}

}  // namespace insoled::server::http
