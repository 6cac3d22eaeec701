#pragma once
// One WebSocket client of /api/v1/wearers/{id}/stream. Its queue is bounded: when it is full the
// oldest sample waiting goes (episode and status messages never do). A client that stays too slow
// is closed: its queue full for stream_slow_close_s, or one message taking that long to leave
// (the socket's send buffer, stream_send_buffer_bytes, full). Closing leaves the hub at once (no
// more messages, no longer counted), lets the message in flight finish, sends a close frame
// (1008, "too slow") and tears the connection down if that has not happened within
// close_grace (10 s). Ping/pong keep-alive and the handshake and idle timeouts are Beast's
// (stream_base::timeout); inbound messages are read and discarded, at most
// stream_max_message_bytes each.
//
// The same code for ws:// and wss:// (a template on the stream under the WebSocket: plain_stream
// or tls_stream, instantiated for both).
//
// Lifetime: shared_from_this() in every handler (STYLE habit 5); the hub holds it weakly.
// Threading: everything on the socket's strand; deliver() may be called from any thread.

#include <chrono>
#include <deque>
#include <memory>

#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core/flat_buffer.hpp>
#include <boost/beast/core/tcp_stream.hpp>
#include <boost/beast/websocket/stream.hpp>

#include "server/http/connection_limits.hpp"
#include "server/http/http_session.hpp"
#include "server/http/http_types.hpp"
#include "server/http/stream_hub.hpp"

namespace insoled::server::http {

template <class Stream>
class stream_session : public stream_client, public std::enable_shared_from_this<stream_session<Stream>> {
 public:
  stream_session(Stream&& stream, std::shared_ptr<stream_hub> hub, const config::http_config& cfg,
                 connection_ticket ticket);

  // Accepts the upgrade `req` (already authorized), then joins the hub.
  void run(request req);
  void deliver(shared_text message, message_kind kind) override;

 private:
  void on_accept(boost::beast::error_code ec);
  void do_read();
  void on_read(boost::beast::error_code ec, std::size_t n);
  void enqueue(shared_text message, message_kind kind);
  void do_write();
  void on_write(boost::beast::error_code ec, std::size_t n);
  void close_slow();
  void send_close();
  void teardown();
  void fail(boost::beast::error_code ec, const char* what);

  boost::beast::websocket::stream<Stream> ws_;
  boost::beast::flat_buffer buffer_;
  std::shared_ptr<stream_hub> hub_;
  std::size_t queue_limit_;
  std::chrono::steady_clock::duration slow_close_;
  connection_ticket ticket_;
  std::deque<std::pair<shared_text, message_kind>> queue_;  // front: in flight when writing_
  bool writing_ = false;
  bool closing_ = false;      // no more messages are queued or written
  bool close_frame_ = false;  // closing_ for being slow: a close frame follows the write in flight
  std::chrono::steady_clock::time_point write_started_;
  std::optional<std::chrono::steady_clock::time_point> full_since_;
  boost::asio::steady_timer close_timer_;  // bounds a slow client's close
};

extern template class stream_session<plain_stream>;
extern template class stream_session<tls_stream>;

}  // namespace insoled::server::http
