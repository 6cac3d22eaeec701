// A WebSocket load client for the live stream (BENCHMARKS.md): N clients on one thread read
// /api/v1/wearers/{id}/stream for a while; prints the latency from each sample's time (t_s, the
// end of its averaging interval; the history sent first is left out) to its arrival, the messages per client and
// second, the time from each client's handshake to its first live sample (what a history sent
// ahead of the live samples delays), and the server's resident memory and CPU from /proc.
//
//   bench_ws_load PORT TOKEN CLIENTS SECONDS SERVER_PID [WEARER [WARMUP_S]]
//
// WARMUP_S (default 15): to connect and take the history before the measurement starts.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <unistd.h>
#include <vector>

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <nlohmann/json.hpp>

#include "proc_stats.hpp"  // beside this file
#include "server/base/host_clock.hpp"

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;

namespace {

struct stats {
  std::vector<double> latency_ms;
  std::vector<double> first_live_ms;  // per client: handshake done to its first live sample
  long samples = 0, other = 0, failed = 0;
  bool measuring = false;
};

class client : public std::enable_shared_from_this<client> {
 public:
  client(asio::io_context& io, stats& s) : ws_(asio::make_strand(io)), stats_(s) {}
  void start(const asio::ip::tcp::endpoint& ep, std::string token, std::string target) {
    token_ = std::move(token);
    target_ = std::move(target);
    beast::get_lowest_layer(ws_).async_connect(ep, [self = shared_from_this(), ep](beast::error_code ec) {
      if (ec) return self->fail();
      self->ws_.set_option(websocket::stream_base::decorator(
          [t = self->token_](websocket::request_type& r) { r.set(beast::http::field::authorization, "Bearer " + t); }));
      self->ws_.async_handshake("127.0.0.1:" + std::to_string(ep.port()), self->target_, [self](beast::error_code e) {
        if (e) return self->fail();
        self->joined_t_s_ = insoled::server::host_now_s();
        self->read();
      });
    });
  }
  void stop() {
    beast::error_code ec;
    beast::get_lowest_layer(ws_).socket().close(ec);
  }

 private:
  void fail() { ++stats_.failed; }
  void read() {
    ws_.async_read(buf_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return;
      const double now = insoled::server::host_now_s();
      const auto text = beast::buffers_to_string(self->buf_.data());
      self->buf_.consume(self->buf_.size());
      // Cheap type check: the messages start with {"cop_l_m" ... (keys sorted); look for "type":"sample".
      if (!self->seen_live_ && text.starts_with("{\"cop_l_m\"")) {
        const auto at = text.find("\"t_s\":");
        if (at != std::string::npos && std::stod(text.substr(at + 6)) > self->joined_t_s_) {
          self->seen_live_ = true;
          self->stats_.first_live_ms.push_back((now - self->joined_t_s_) * 1000);
        }
      }
      if (self->stats_.measuring) {
        if (text.starts_with("{\"type\":\"history\"")) {
          ++self->stats_.other;  // the history, one message first (samples inside, not live)
        } else if (text.find("\"type\":\"sample\"") != std::string::npos) {
          const auto at = text.find("\"t_s\":");
          const double t = at == std::string::npos ? 0 : std::stod(text.substr(at + 6));
          if (t > self->joined_t_s_ + 0.1) {  // live, not the history sent first
            self->stats_.latency_ms.push_back((now - t) * 1000);
            ++self->stats_.samples;
          }
        } else {
          ++self->stats_.other;
        }
      }
      self->read();
    });
  }
  websocket::stream<beast::tcp_stream> ws_;
  beast::flat_buffer buf_;
  stats& stats_;
  std::string token_, target_;
  double joined_t_s_ = 1e300;
  bool seen_live_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 6) {
    std::fprintf(stderr, "usage: bench_ws_load PORT TOKEN CLIENTS SECONDS SERVER_PID [WEARER [WARMUP_S]]\n");
    return 2;
  }
  const auto port = static_cast<unsigned short>(std::stoi(argv[1]));
  const std::string token = argv[2];
  const int n = std::stoi(argv[3]);
  const double seconds = std::stod(argv[4]);
  const int pid = std::stoi(argv[5]);
  const std::string wearer = argc > 6 ? argv[6] : "bench";
  const double warmup_s = argc > 7 ? std::stod(argv[7]) : 15;
  asio::io_context io(1);
  stats s;
  std::vector<std::shared_ptr<client>> clients;
  const asio::ip::tcp::endpoint ep(asio::ip::make_address("127.0.0.1"), port);
  for (int i = 0; i < n; ++i) {
    clients.push_back(std::make_shared<client>(io, s));
    clients.back()->start(ep, token, "/api/v1/wearers/" + wearer + "/stream");
  }
  // 15 s to connect and take the history, then measure.
  asio::steady_timer warm(io, std::chrono::milliseconds(static_cast<long>(warmup_s * 1000)));
  double cpu0 = 0;
  warm.async_wait([&](beast::error_code) {
    s.measuring = true;
    cpu0 = insoled::bench::cpu_s(pid);
  });
  asio::steady_timer end(io, std::chrono::milliseconds(static_cast<long>((warmup_s + seconds) * 1000)));
  double cpu1 = 0;
  long rss_kb = 0;
  end.async_wait([&](beast::error_code) {
    s.measuring = false;
    cpu1 = insoled::bench::cpu_s(pid);
    rss_kb = insoled::bench::status_kib(pid, "VmRSS");
    for (auto& c : clients) c->stop();
  });
  io.run();
  auto& l = s.latency_ms;
  std::sort(l.begin(), l.end());
  auto pct = [&](double p) {
    return l.empty() ? 0.0 : l[std::min(l.size() - 1, static_cast<std::size_t>(p * static_cast<double>(l.size())))];
  };
  std::printf("clients %d (failed %ld), %.0f s: %.1f samples/s per client, %ld other messages\n", n, s.failed, seconds,
              static_cast<double>(s.samples) / seconds / n, s.other);
  std::printf("latency ms: p50 %.2f  p99 %.2f  max %.2f\n", pct(0.5), pct(0.99), l.empty() ? 0.0 : l.back());
  auto& f = s.first_live_ms;
  std::sort(f.begin(), f.end());
  auto fpct = [&](double p) {
    return f.empty() ? 0.0 : f[std::min(f.size() - 1, static_cast<std::size_t>(p * static_cast<double>(f.size())))];
  };
  std::printf("first live sample after the handshake, ms (%zu clients): p50 %.1f  p99 %.1f  max %.1f\n", f.size(),
              fpct(0.5), fpct(0.99), f.empty() ? 0.0 : f.back());
  std::printf("server: VmRSS %.1f MB, CPU %.1f %% of a core\n", static_cast<double>(rss_kb) / 1024.0,
              100.0 * (cpu1 - cpu0) / seconds);
  return 0;
}
