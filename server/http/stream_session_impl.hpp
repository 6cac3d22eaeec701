#pragma once
// The template code of stream_session<Stream> (stream_session.hpp), included only by the two files that
// instantiate it, stream_session_plain.cpp and stream_session_tls.cpp: one per stream, so that the two
// instantiations (Beast's heaviest code, minutes each under the sanitizers) compile in parallel.

#include <boost/asio/dispatch.hpp>
#include <boost/asio/post.hpp>
#include <boost/beast/core/bind_handler.hpp>
#include <boost/beast/websocket/error.hpp>
#include <boost/beast/websocket/ssl.hpp>

#include "server/base/log.hpp"
#include "server/http/stream_session.hpp"

namespace insoled::server::http {

namespace beast = boost::beast;
namespace websocket = boost::beast::websocket;

namespace stream_session_detail {
inline constexpr auto close_grace = std::chrono::seconds(10);  // a slow client's close: frame or teardown
}  // namespace stream_session_detail

template <class Stream>
stream_session<Stream>::stream_session(Stream&& stream, std::shared_ptr<stream_hub> hub, const config::http_config& cfg,
                                       connection_ticket ticket)
    : ws_(std::move(stream)),
      hub_(std::move(hub)),
      queue_limit_(cfg.stream_queue_messages),
      slow_close_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(cfg.stream_slow_close_s))),
      ticket_(std::move(ticket)),
      close_timer_(ws_.get_executor()) {
  // What the kernel holds for a client that reads nothing, so that its slowness reaches the
  // queue (and the close) within seconds instead of after megabytes of autotuned buffer.
  beast::error_code ignored;
  beast::get_lowest_layer(ws_).socket().set_option(
      boost::asio::socket_base::send_buffer_size(static_cast<int>(cfg.stream_send_buffer_bytes)), ignored);
  // Each message goes out when written: without this, Nagle holds a message back until the
  // client has acknowledged the one before (up to its delayed-ACK time, 40 ms), and a client
  // catching up on its history falls further behind.
  beast::get_lowest_layer(ws_).socket().set_option(boost::asio::ip::tcp::no_delay(true), ignored);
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

template <class Stream>
void stream_session<Stream>::fail(beast::error_code ec, const char* what) {
  if (ec == boost::asio::error::operation_aborted || ec == websocket::error::closed) return;
  log(log_level::debug, "stream: ", what, ": ", ec.message());
}

template <class Stream>
void stream_session<Stream>::run(request req) {
  beast::get_lowest_layer(ws_).expires_never();  // the websocket timeouts apply from here
  ws_.async_accept(req, beast::bind_front_handler(&stream_session<Stream>::on_accept, this->shared_from_this()));
}

template <class Stream>
void stream_session<Stream>::on_accept(beast::error_code ec) {
  if (ec) return fail(ec, "accept");
  hub_->join(this->shared_from_this());
  do_read();
}

template <class Stream>
void stream_session<Stream>::do_read() {
  ws_.async_read(buffer_, beast::bind_front_handler(&stream_session<Stream>::on_read, this->shared_from_this()));
}

template <class Stream>
void stream_session<Stream>::on_read(beast::error_code ec, std::size_t) {
  if (ec) {
    closing_ = true;
    close_timer_.cancel();    // Beast has ended the connection (a close handshake, a timeout, an error)
    return fail(ec, "read");  // closed, too big a message, timeout: the session ends
  }
  buffer_.consume(buffer_.size());  // the client has nothing to say yet
  do_read();
}

template <class Stream>
void stream_session<Stream>::deliver(shared_text message, message_kind kind) {
  boost::asio::post(ws_.get_executor(), [self = this->shared_from_this(), m = std::move(message), kind]() mutable {
    self->enqueue(std::move(m), kind);
  });
}

template <class Stream>
void stream_session<Stream>::enqueue(shared_text message, message_kind kind) {
  if (closing_) return;
  const auto now = std::chrono::steady_clock::now();
  if (writing_ && now - write_started_ >= slow_close_) return close_slow();  // the socket takes nothing
  if (queue_.size() >= queue_limit_) {
    if (!full_since_) full_since_ = now;
    // Drop the oldest sample not in flight; episode and status messages stay.
    auto it = queue_.begin() + (writing_ ? 1 : 0);
    while (it != queue_.end() && it->second != message_kind::sample) ++it;
    if (it != queue_.end())
      queue_.erase(it);
    else if (kind == message_kind::sample)
      return;  // nothing older to drop: this one goes
    if (now - *full_since_ >= slow_close_) return close_slow();
  } else {
    full_since_.reset();
  }
  queue_.emplace_back(std::move(message), kind);
  if (queue_.size() > 4 * queue_limit_) return close_slow();  // only episodes and status: still bounded
  if (!writing_) do_write();
}

template <class Stream>
void stream_session<Stream>::do_write() {
  writing_ = true;
  write_started_ = std::chrono::steady_clock::now();
  ws_.text(true);
  ws_.async_write(boost::asio::buffer(*queue_.front().first),
                  beast::bind_front_handler(&stream_session<Stream>::on_write, this->shared_from_this()));
}

template <class Stream>
void stream_session<Stream>::on_write(beast::error_code ec, std::size_t) {
  writing_ = false;
  if (ec) {
    closing_ = true;
    close_timer_.cancel();
    return fail(ec, "write");
  }
  queue_.pop_front();
  if (close_frame_) return send_close();
  if (!queue_.empty() && !closing_) do_write();
}

template <class Stream>
void stream_session<Stream>::close_slow() {
  closing_ = true;
  close_frame_ = true;
  log(log_level::info, "stream: closing a client too slow for ", std::chrono::duration<double>(slow_close_).count(),
      " s");
  hub_->leave(this->weak_from_this());
  if (writing_)
    queue_.erase(queue_.begin() + 1, queue_.end());  // the one in flight finishes first
  else
    queue_.clear();
  close_timer_.expires_after(stream_session_detail::close_grace);
  close_timer_.async_wait([self = this->shared_from_this()](beast::error_code ec) {
    if (!ec) self->teardown();
  });
  if (!writing_) send_close();
}

template <class Stream>
void stream_session<Stream>::send_close() {
  close_frame_ = false;
  ws_.async_close(websocket::close_reason(websocket::close_code::policy_error, "too slow"),
                  [self = this->shared_from_this()](beast::error_code ec) {
                    if (ec) self->fail(ec, "close");
                    // The client's close frame (or its end) reaches the pending read; the timer
                    // still bounds the case where neither comes.
                  });
}

template <class Stream>
void stream_session<Stream>::teardown() {
  beast::error_code ignored;
  beast::get_lowest_layer(ws_).socket().shutdown(boost::asio::ip::tcp::socket::shutdown_both, ignored);
  beast::get_lowest_layer(ws_).socket().close(ignored);
}

}  // namespace insoled::server::http
