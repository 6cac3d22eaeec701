#include "server/http/stream_session.hpp"

#include <boost/asio/dispatch.hpp>
#include <boost/asio/post.hpp>
#include <boost/beast/core/bind_handler.hpp>
#include <boost/beast/websocket/error.hpp>

#include "server/log.hpp"

namespace insoled::server::http {

namespace beast = boost::beast;
namespace websocket = boost::beast::websocket;

stream_session::stream_session(beast::tcp_stream&& stream, std::shared_ptr<stream_hub> hub,
                               const config::http_config& cfg, connection_ticket ticket)
    : ws_(std::move(stream)),
      hub_(std::move(hub)),
      queue_limit_(cfg.stream_queue_messages),
      slow_close_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(cfg.stream_slow_close_s))),
      ticket_(std::move(ticket)) {
  websocket::stream_base::timeout t;
  t.handshake_timeout = std::chrono::seconds(10);
  t.idle_timeout = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(cfg.stream_idle_timeout_s));
  t.keep_alive_pings = true;
  ws_.set_option(t);
  ws_.read_message_max(cfg.stream_max_message_bytes);
  ws_.set_option(websocket::stream_base::decorator([](websocket::response_type& res) {
    res.set(beast_http::field::server, "insoled");
    set_security_headers(res);
  }));
}

void stream_session::fail(beast::error_code ec, const char* what) {
  if (ec == boost::asio::error::operation_aborted || ec == websocket::error::closed) return;
  log(log_level::debug, "stream: ", what, ": ", ec.message());
}

void stream_session::run(request req) {
  beast::get_lowest_layer(ws_).expires_never();  // the websocket timeouts apply from here
  ws_.async_accept(req, beast::bind_front_handler(&stream_session::on_accept, shared_from_this()));
}

void stream_session::on_accept(beast::error_code ec) {
  if (ec) return fail(ec, "accept");
  hub_->join(shared_from_this());
  do_read();
}

void stream_session::do_read() {
  ws_.async_read(buffer_, beast::bind_front_handler(&stream_session::on_read, shared_from_this()));
}

void stream_session::on_read(beast::error_code ec, std::size_t) {
  if (ec) {
    closing_ = true;
    return fail(ec, "read");  // closed, too big a message, timeout: the session ends
  }
  buffer_.consume(buffer_.size());  // the client has nothing to say yet
  do_read();
}

void stream_session::deliver(shared_text message, message_kind kind) {
  boost::asio::post(ws_.get_executor(), [self = shared_from_this(), m = std::move(message), kind]() mutable {
    self->enqueue(std::move(m), kind);
  });
}

void stream_session::enqueue(shared_text message, message_kind kind) {
  if (closing_) return;
  const auto now = std::chrono::steady_clock::now();
  if (queue_.size() >= queue_limit_) {
    if (!full_since_) full_since_ = now;
    // Drop the oldest sample not in flight; episode and status messages stay.
    auto it = queue_.begin() + (writing_ ? 1 : 0);
    while (it != queue_.end() && it->second != message_kind::sample) ++it;
    if (it != queue_.end()) queue_.erase(it);
    else if (kind == message_kind::sample) return;  // nothing older to drop: this one goes
    if (now - *full_since_ >= slow_close_) return close_slow();
  } else {
    full_since_.reset();
  }
  queue_.emplace_back(std::move(message), kind);
  if (queue_.size() > 4 * queue_limit_) return close_slow();  // only episodes and status: still bounded
  if (!writing_) do_write();
}

void stream_session::do_write() {
  writing_ = true;
  ws_.text(true);
  ws_.async_write(boost::asio::buffer(*queue_.front().first),
                  beast::bind_front_handler(&stream_session::on_write, shared_from_this()));
}

void stream_session::on_write(beast::error_code ec, std::size_t) {
  writing_ = false;
  if (ec) {
    closing_ = true;
    return fail(ec, "write");
  }
  queue_.pop_front();
  if (!queue_.empty() && !closing_) do_write();
}

void stream_session::close_slow() {
  closing_ = true;
  log(log_level::info, "stream: closing a client too slow for ", std::chrono::duration<double>(slow_close_).count(), " s");
  if (!writing_) {
    queue_.clear();
    ws_.async_close(websocket::close_reason(websocket::close_code::policy_error, "too slow"),
                    [self = shared_from_this()](beast::error_code) {});
  } else {
    // A write is stuck in the socket: no close frame can follow it; drop the connection.
    beast::error_code ignored;
    beast::get_lowest_layer(ws_).socket().shutdown(boost::asio::ip::tcp::socket::shutdown_both, ignored);
    beast::get_lowest_layer(ws_).socket().close(ignored);
  }
}

}  // namespace insoled::server::http
