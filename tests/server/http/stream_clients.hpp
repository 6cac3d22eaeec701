#pragma once
// N dashboard-like clients of the live stream (/api/v1/wearers/{id}/stream) on one thread of their
// own: each connects with a bearer token, reads every message and counts it by type, and, as the
// dashboard does, connects again a second after its connection ends. For the soak: what each
// client got, and how often a connection ended while the test had not asked for it.
//
// Threading: the clients run on the object's thread; counts() may be called from any thread.
// Lifetime: stop() (or the destructor) closes every connection and joins the thread, bounded by
// the io_context's own end (every operation is on a socket that stop() closes).

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>

namespace insoled::test {

struct stream_counts {
  std::uint64_t samples = 0, statuses = 0, episodes = 0, histories = 0, other = 0;
  std::uint64_t connects = 0;  // handshakes that succeeded
  std::uint64_t drops = 0;     // connections that ended (or failed) while the clients were running
};

class stream_clients {
 public:
  stream_clients(std::uint16_t port, std::string token, const std::string& wearer, int n)
      : token_(std::move(token)), target_("/api/v1/wearers/" + wearer + "/stream"), guard_(io_.get_executor()) {
    const boost::asio::ip::tcp::endpoint ep(boost::asio::ip::make_address("127.0.0.1"), port);
    for (int i = 0; i < n; ++i) clients_.push_back(std::make_shared<client>(*this, ep));
    for (auto& c : clients_) c->connect();
    thread_ = std::thread([this] { io_.run(); });
  }
  ~stream_clients() { stop(); }
  stream_clients(const stream_clients&) = delete;
  stream_clients& operator=(const stream_clients&) = delete;

  void stop() {
    if (stopping_.exchange(true)) return;
    boost::asio::post(io_, [this] {
      for (auto& c : clients_) c->close();
      guard_.reset();
    });
    thread_.join();
  }

  // Per client, in the order they were made.
  std::vector<stream_counts> counts() const {
    std::vector<stream_counts> out;
    std::lock_guard lock(mutex_);
    for (const auto& c : clients_) out.push_back(c->counts);
    return out;
  }

 private:
  class client : public std::enable_shared_from_this<client> {
   public:
    client(stream_clients& owner, boost::asio::ip::tcp::endpoint ep) : owner_(owner), ep_(ep), retry_(owner.io_) {}

    void connect() {
      namespace beast = boost::beast;
      namespace websocket = beast::websocket;
      ws_.emplace(boost::asio::make_strand(owner_.io_));
      beast::get_lowest_layer(*ws_).async_connect(ep_, [self = shared_from_this()](beast::error_code ec) {
        if (ec) return self->ended();
        self->ws_->set_option(websocket::stream_base::decorator([t = self->owner_.token_](websocket::request_type& r) {
          r.set(beast::http::field::authorization, "Bearer " + t);
        }));
        self->ws_->async_handshake("127.0.0.1:" + std::to_string(self->ep_.port()), self->owner_.target_,
                                   [self](beast::error_code e) {
                                     if (e) return self->ended();
                                     self->add([](stream_counts& c) { ++c.connects; });
                                     self->read();
                                   });
      });
    }

    void close() {
      boost::beast::error_code ignored;
      retry_.cancel();
      if (ws_) boost::beast::get_lowest_layer(*ws_).socket().close(ignored);
    }

    stream_counts counts;  // guarded by owner_.mutex_

   private:
    template <class F>
    void add(F f) {
      std::lock_guard lock(owner_.mutex_);
      f(counts);
    }

    void read() {
      ws_->async_read(buf_, [self = shared_from_this()](boost::beast::error_code ec, std::size_t) {
        if (ec) return self->ended();
        const auto text = boost::beast::buffers_to_string(self->buf_.data());
        self->buf_.consume(self->buf_.size());
        // The messages' keys are sorted, so "type" is not first: a search, not a parse (tens of
        // thousands of messages a second reach the clients in a fast replay).
        self->add([&](stream_counts& c) {
          if (text.find("\"type\":\"sample\"") != std::string::npos)
            ++c.samples;
          else if (text.find("\"type\":\"status\"") != std::string::npos)
            ++c.statuses;
          else if (text.find("\"type\":\"episode\"") != std::string::npos)
            ++c.episodes;
          else if (text.find("\"type\":\"history\"") != std::string::npos)
            ++c.histories;
          else
            ++c.other;
        });
        self->read();
      });
    }

    // The connection ended or could not be made: counted, and made again a second later, as the
    // dashboard does (not once the clients are stopping).
    void ended() {
      if (owner_.stopping_) return;
      add([](stream_counts& c) { ++c.drops; });
      retry_.expires_after(std::chrono::seconds(1));
      retry_.async_wait([self = shared_from_this()](boost::beast::error_code ec) {
        if (!ec && !self->owner_.stopping_) self->connect();
      });
    }

    stream_clients& owner_;
    boost::asio::ip::tcp::endpoint ep_;
    boost::asio::steady_timer retry_;
    std::optional<boost::beast::websocket::stream<boost::beast::tcp_stream>> ws_;
    boost::beast::flat_buffer buf_;
  };

  boost::asio::io_context io_;
  std::string token_, target_;
  boost::asio::executor_work_guard<boost::asio::io_context::executor_type> guard_;
  std::atomic<bool> stopping_{false};
  mutable std::mutex mutex_;
  std::vector<std::shared_ptr<client>> clients_;
  std::thread thread_;
};

}  // namespace insoled::test
