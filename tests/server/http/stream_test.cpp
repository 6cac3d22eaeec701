// The live stream over a real WebSocket: the history first, in one message, the configured rate, episodes, limits.
#include <sys/socket.h>
#include <sys/time.h>
#include <thread>

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core/buffers_to_string.hpp>
#include <boost/beast/core/tcp_stream.hpp>
#include <boost/beast/websocket.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "server/base/host_clock.hpp"
#include "tests/server/http/http_test_support.hpp"

using namespace insoled;
using nlohmann::json;
namespace asio = boost::asio;
namespace beast = boost::beast;
namespace websocket = boost::beast::websocket;

namespace {

const std::string stream_path = "/api/v1/wearers/" + test::wearer_id + "/stream";

core::pipeline_sample sample_at(double t_s, double force) {
  core::pipeline_sample s;
  s.sample.t_s = t_s;
  s.sample.st = core::state::walking;
  s.sample.confidence = 0.9;
  s.force_n.fill(force);
  s.factors.grf_n = 10 * force;
  return s;
}

// Publishes `seconds` of 100 Hz samples from t0_s, as the link's strand would.
double publish(server::status_board& board, double t0_s, double seconds) {
  const int n = static_cast<int>(seconds * 100);
  for (int i = 0; i < n; ++i) board.publish(sample_at(t0_s + i * 0.01 + 0.001, i % 100));
  return t0_s + n * 0.01;
}

struct ws_client {
  asio::io_context io;
  websocket::stream<beast::tcp_stream> ws{io};

  // Throws beast::system_error when the handshake is refused.
  explicit ws_client(std::uint16_t port, const std::string& token = test::clinician_token, int rcvbuf = 0,
                     const std::string& target = stream_path) {
    auto& tcp = beast::get_lowest_layer(ws);
    tcp.socket().open(asio::ip::tcp::v4());
    if (rcvbuf) tcp.socket().set_option(asio::socket_base::receive_buffer_size(rcvbuf));
    // Blocking reads give up after 10 s (the stream's expiry bounds asynchronous ones only).
    const timeval limit{10, 0};
    ::setsockopt(tcp.socket().native_handle(), SOL_SOCKET, SO_RCVTIMEO, &limit, sizeof limit);
    tcp.expires_after(std::chrono::seconds(10));
    tcp.connect(asio::ip::tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
    ws.set_option(websocket::stream_base::decorator([token](websocket::request_type& req) {
      if (!token.empty()) req.set(beast::http::field::authorization, "Bearer " + token);
    }));
    ws.handshake("127.0.0.1:" + std::to_string(port), target);
  }
  json next() {
    beast::flat_buffer b;
    beast::get_lowest_layer(ws).expires_after(std::chrono::seconds(10));
    ws.read(b);
    return json::parse(beast::buffers_to_string(b.data()));
  }
  // The next message of `type`, skipping others.
  json next_of(const std::string& type) {
    for (int i = 0; i < 10000; ++i) {
      auto m = next();
      if (m["type"] == type) return m;
    }
    return {};
  }
};

}  // namespace

TEST(stream, refuses_a_client_without_a_token) {
  test::http_fixture server(test::http_fixture::default_config(), 0, false);
  try {
    ws_client c(server.port(), "");
    FAIL() << "handshake accepted";
  } catch (const beast::system_error& e) {
    EXPECT_EQ(e.code(), websocket::error::upgrade_declined);
  }
}

TEST(stream, a_new_client_first_gets_the_last_10_s_in_one_message_then_live_samples_at_25_hz) {
  test::http_fixture server(test::http_fixture::default_config(), 0, false);
  const double t0 = std::floor(server::host_now_s());
  double t = publish(server.status(), t0, 15);  // 15 s: only the last 10 s are kept
  ws_client c(server.port());
  auto first = c.next();
  ASSERT_EQ(first["type"], "history");
  const auto& samples = first["samples"];
  ASSERT_TRUE(samples.is_array());
  EXPECT_TRUE(first["episodes"].is_array());
  EXPECT_TRUE(first["episodes"].empty());
  EXPECT_NEAR(static_cast<double>(samples.size()), 250, 2);
  ASSERT_FALSE(samples.empty());
  EXPECT_NEAR(samples.front()["t_s"].get<double>(), t - 10, 0.05);
  EXPECT_NEAR(samples.back()["t_s"].get<double>(), t, 0.05);
  double last_t = 0;
  for (const auto& m : samples) {  // each one a sample message as sent live, oldest first
    ASSERT_EQ(m["type"], "sample");
    EXPECT_GT(m["t_s"].get<double>(), last_t);
    last_t = m["t_s"];
  }
  // Live: 2 s at 100 Hz in, 50 averaged samples of 4 out, fields as docs/api.md says.
  const double live_from = t;
  t = publish(server.status(), t, 2);
  int live = 0;
  while (live < 50) {
    auto m = c.next();
    if (m["type"] != "sample") continue;
    ASSERT_GT(m["t_s"].get<double>(), live_from);
    EXPECT_EQ(m["samples"], 4);
    EXPECT_EQ(m["force_n"].size(), 10u);
    EXPECT_EQ(m["state"], "walking");
    for (const char* k :
         {"grf_n", "grf_l_n", "grf_r_n", "cop_m", "cop_l_m", "cop_r_m", "probability", "walking_probability"})
      EXPECT_TRUE(m.contains(k)) << k;
    ++live;
  }
}

TEST(stream, episodes_as_they_open_and_close_and_for_late_clients_too) {
  test::http_fixture server(test::http_fixture::default_config(), 0, false);
  const double t0 = std::floor(server::host_now_s());
  publish(server.status(), t0, 0.1);
  ws_client early(server.port());
  EXPECT_FALSE(early.next_of("history")["samples"].empty());  // joined
  core::episode e;
  e.st = core::state::walking;
  e.start_t_s = t0;
  e.end_t_s = t0 + 30;
  e.steps = 50;
  e.classifier = "ann";
  server.status().publish_episode({server::episode_event::kind::started, e});
  server.status().publish_episode({server::episode_event::kind::ended, e});
  auto m = early.next_of("episode");
  EXPECT_EQ(m["event"], "started");
  EXPECT_EQ(m["episode"]["in_progress"], true);
  m = early.next_of("episode");
  EXPECT_EQ(m["event"], "ended");
  EXPECT_EQ(m["episode"]["steps"], 50);
  EXPECT_EQ(m["episode"]["state"], "walking");
  // A late client gets them in its history message, oldest first.
  ws_client late(server.port());
  const auto h = late.next_of("history");
  ASSERT_EQ(h["episodes"].size(), 2u);
  EXPECT_EQ(h["episodes"][0]["type"], "episode");
  EXPECT_EQ(h["episodes"][0]["event"], "started");
  EXPECT_EQ(h["episodes"][1]["event"], "ended");
  EXPECT_EQ(h["episodes"][1]["episode"]["steps"], 50);
}

TEST(stream, status_once_a_second) {
  test::http_fixture server(test::http_fixture::default_config(), 0, false);
  ws_client c(server.port());
  const auto a = c.next_of("status");
  const auto b = c.next_of("status");
  EXPECT_EQ(a["link"], "connecting");
  EXPECT_NEAR(b["t_s"].get<double>() - a["t_s"].get<double>(), 1.0, 0.3);
}

// A client that reads nothing: the server's kernel buffer for it is small (4 KB asked), so the
// message in flight stalls and its queue of 64 fills; within 0.3 s of that the server drops it
// from the stream (the other client stays), and when the slow client reads again what is
// buffered, the close frame (1008 "too slow") follows. Every wait is on an event with a deadline;
// each blocking read gives up after 10 s (SO_RCVTIMEO).
TEST(stream, a_client_too_slow_is_bounded_then_closed) {
  auto cfg = test::http_fixture::default_config();
  cfg.stream_queue_messages = 64;
  cfg.stream_slow_close_s = 0.3;
  cfg.stream_send_buffer_bytes = 4096;
  test::http_fixture server(cfg, 0, false);
  ws_client slow(server.port(), test::clinician_token, 4096);
  ws_client fine(server.port());
  double t = std::floor(server::host_now_s());
  t = publish(server.status(), t, 0.1);
  slow.next_of("history");  // joined; from here it reads nothing
  fine.next_of("history");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  int rounds = 0;
  while (server.server().stream_clients() > 1 && std::chrono::steady_clock::now() < deadline) {
    t = publish(server.status(), t, 0.4);  // 10 messages: the other client's queue of 64 never fills
    for (json m; !(m["type"] == "sample" && m["t_s"].get<double>() >= t - 0.05);) m = fine.next();  // keeps up
    ++rounds;
  }
  ASSERT_EQ(server.server().stream_clients(), 1u) << "the slow client was not dropped in 60 s, " << rounds << " rounds";
  // The other client still gets the stream.
  t = publish(server.status(), t, 0.4);
  for (json m; !(m["type"] == "sample" && m["t_s"].get<double>() >= t - 0.05);) m = fine.next();
  // The slow one reads what was buffered for it, then the close frame.
  beast::flat_buffer b;
  beast::error_code ec;
  const auto read_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!ec && std::chrono::steady_clock::now() < read_deadline) {
    slow.ws.read(b, ec);
    b.consume(b.size());
  }
  ASSERT_EQ(ec, websocket::error::closed) << ec.message();
  EXPECT_EQ(slow.ws.reason().code, websocket::close_code::policy_error);
  EXPECT_EQ(std::string(slow.ws.reason().reason.c_str()), "too slow");
}

TEST(stream, an_inbound_message_over_the_limit_closes_the_client) {
  test::http_fixture server(test::http_fixture::default_config(), 0, false);
  ws_client c(server.port());
  c.ws.write(asio::buffer(std::string(10000, 'x')));
  beast::flat_buffer b;
  beast::error_code ec;
  for (int i = 0; i < 1000 && !ec; ++i) {
    c.ws.read(b, ec);
    b.consume(b.size());
  }
  // Beast fails the connection with close code 1009; the client may see the close frame or, when
  // the socket is torn down first, a broken pipe, a reset, an end of stream or (its own reply to
  // the close failing on a socket already shut down, seen under load) "not connected". Either way
  // it is over, without a timeout.
  EXPECT_TRUE(ec == websocket::error::closed || ec == asio::error::broken_pipe || ec == asio::error::connection_reset ||
              ec == asio::error::eof || ec == asio::error::not_connected)
      << ec.message();
}
