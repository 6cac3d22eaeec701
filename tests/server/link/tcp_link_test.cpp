// The TCP source against a listener on 127.0.0.1: frames over one connection, the bridge closes
// it, the daemon reconnects and the stream goes on.
#include <memory>
#include <poll.h>
#include <stdexcept>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "server/link/tcp_source.hpp"
#include "tests/server/link/frame_script.hpp"
#include "tests/server/link/link_harness.hpp"
#include "tests/support/tcp_listener.hpp"

using namespace insoled;

namespace {

using listener = test::tcp_listener;

void send_all(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::send(fd, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
    if (n <= 0) throw std::runtime_error("send failed");
    done += static_cast<std::size_t>(n);
  }
}

// The daemon's link to the bridge behind `l`, with model `m`'s TAM, reconnecting after 20 ms.
std::unique_ptr<test::link_harness> link_to(const listener& l, const core::model& m = test::test_model()) {
  server::link_params params;
  params.backoff_initial_s = 0.02;
  const std::uint16_t port = l.port;
  return std::make_unique<test::link_harness>(
      [port](boost::asio::any_io_executor ex) { return std::make_unique<server::tcp_source>(ex, "127.0.0.1", port); },
      params, m, core::classifier_method::tam);
}

}  // namespace

TEST(tcp_link, reads_frames_from_a_bridge_and_reconnects_when_it_closes) {
  listener l;
  auto link = link_to(l);
  auto& h = *link;

  const auto a = test::make_wire_segment(0, 1500, {}, 3);
  const auto b = test::make_wire_segment(2000, 1500, {}, 4);
  int c = l.accept_one();
  ASSERT_GE(c, 0);
  send_all(c, a.bytes);
  ASSERT_TRUE(h.wait([&](const auto& s) { return test::all_published(s, a.delivered.size()); }));
  ::close(c);  // the bridge drops the connection: end of stream

  c = l.accept_one();
  ASSERT_GE(c, 0);
  send_all(c, b.bytes);
  const auto total = a.delivered.size() + b.delivered.size();
  ASSERT_TRUE(h.wait([&](const auto& s) { return test::all_published(s, total); }));
  ::close(c);
  const auto st = h.status().snapshot(0);
  h.stop();

  EXPECT_EQ(st.counters.connects, 2u);
  EXPECT_EQ(st.counters.link_downs, 1u);
  EXPECT_EQ(st.counters.gaps, 1u);
  EXPECT_EQ(st.counters.frames.crc_errors, a.corrupted + b.corrupted);
  EXPECT_EQ(st.counters.frames.lost_samples, a.lost + b.lost);
  auto frames = a.delivered;
  frames.insert(frames.end(), b.delivered.begin(), b.delivered.end());
  const auto cmp = test::compare_with_offline(
      h.samples(), test::offline_states(frames, test::test_model(), core::classifier_method::tam));
  EXPECT_FALSE(cmp.sizes_differ);
  EXPECT_EQ(cmp.mismatches, 0u);
}

TEST(tcp_link, a_refused_connection_is_retried_with_backoff_and_never_gives_up) {
  std::uint16_t port;
  {
    listener closed_again;  // an ephemeral port nobody listens on any more
    port = closed_again.port;
  }
  server::link_params params;
  params.backoff_initial_s = 0.01;
  params.backoff_max_s = 0.04;
  test::link_harness h(
      [&](boost::asio::any_io_executor ex) { return std::make_unique<server::tcp_source>(ex, "127.0.0.1", port); },
      params);
  ASSERT_TRUE(
      h.wait([](const auto& s) { return s.counters.open_failures >= 5 && s.link == server::link_state::down; }));
  const auto st = h.status().snapshot(0);
  EXPECT_NE(st.last_error.find("cannot open tcp 127.0.0.1:"), std::string::npos) << st.last_error;
}

TEST(tcp_link, a_bridging_post_filter_releases_what_it_holds_back_when_the_link_goes_down_and_at_stop) {
  // The bridge (core/classify/run_bridge.hpp) holds every decision back 39 samples; a link down and the
  // stop must release them, so that no sample is lost and the states are the offline ones.
  auto m = test::test_model();
  m.tam_filter.bridge_samples = 40;
  listener l;
  auto link = link_to(l, m);
  auto& h = *link;

  ASSERT_EQ(h.lag_samples(), 39u);
  const auto a = test::make_wire_segment(0, 1500, {}, 3);
  const auto b = test::make_wire_segment(2000, 1500, {}, 4);
  int c = l.accept_one();
  ASSERT_GE(c, 0);
  send_all(c, a.bytes);
  // Everything but the last 39 while the link is up ...
  ASSERT_TRUE(h.wait([&](const auto& s) { return test::all_published(s, a.delivered.size(), 39); }));
  ::close(c);
  // ... and the rest once it is down.
  ASSERT_TRUE(h.wait([&](const auto& s) { return s.samples == a.delivered.size(); }));

  c = l.accept_one();
  ASSERT_GE(c, 0);
  send_all(c, b.bytes);
  const auto total = a.delivered.size() + b.delivered.size();
  ASSERT_TRUE(h.wait([&](const auto& s) { return test::all_published(s, total, 39); }));
  h.stop();  // the connection is still open: the stop releases the last 39
  ::close(c);

  auto frames = a.delivered;
  frames.insert(frames.end(), b.delivered.begin(), b.delivered.end());
  const auto got = h.samples();
  const auto cmp = test::compare_with_offline(got, test::offline_states(frames, m, core::classifier_method::tam));
  EXPECT_FALSE(cmp.sizes_differ);
  EXPECT_EQ(cmp.mismatches, 0u);
  const auto unbridged =
      test::compare_with_offline(got, test::offline_states(frames, test::test_model(), core::classifier_method::tam));
  EXPECT_GT(unbridged.mismatches, 0u) << "the bridge changed nothing: the test does not test it";
}
