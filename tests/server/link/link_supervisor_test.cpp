// The link supervisor against a scripted source (scripted_source.hpp): one behaviour per test,
// no terminal, no socket. The real-pty and TCP tests (pty_link_test, tcp_link_test) stay as the
// end-to-end checks.
#include "server/link/link_supervisor.hpp"

#include <future>
#include <mutex>
#include <thread>

#include <boost/asio/io_context.hpp>
#include <boost/asio/strand.hpp>
#include <gtest/gtest.h>

#include "server/base/host_clock.hpp"
#include "tests/server/link/frame_script.hpp"
#include "tests/server/link/scripted_source.hpp"

using namespace insoled;

namespace {

std::string frames(std::uint64_t first_k, std::uint64_t count) {
  return test::make_wire_segment(first_k, count, test::fault_plan{.garbage = false, .corrupt = false, .drop = false})
      .bytes;
}

// A supervisor on its own strand and io thread, fed by a scripted source; stops within 5 s.
class supervised {
 public:
  supervised(std::deque<test::script_step> script, server::link_params params)
      : status_(server::host_now_s(), "scripted", "tam"), opens_(std::make_shared<std::atomic<int>>(0)) {
    auto strand = boost::asio::make_strand(io_);
    server::link_handlers h;
    h.on_sample = [this](const core::raw_frame& f, double, bool) {
      std::lock_guard lock(mutex_);
      seqs_.push_back(f.seq);
    };
    h.on_gap = [this](double, double) {
      std::lock_guard lock(mutex_);
      ++gaps_;
    };
    h.on_link_down = [] {};
    link_ = std::make_shared<server::link_supervisor>(
        strand, std::make_unique<test::scripted_source>(strand, std::move(script), opens_), params, std::move(h),
        status_);
    link_->start();
    thread_ = std::thread([this] { io_.run(); });
  }
  ~supervised() { stop(); }

  bool wait(const std::function<bool(const server::link_counters&)>& done) {
    return status_.wait_until([&](const server::status_snapshot& s) { return done(s.counters); },
                              std::chrono::steady_clock::now() + std::chrono::seconds(10));
  }
  server::link_counters counters() const { return status_.snapshot(0).counters; }
  std::vector<std::uint16_t> seqs() const {
    std::lock_guard lock(mutex_);
    return seqs_;
  }
  int opens() const { return *opens_; }
  void stop() {
    if (!link_) return;
    link_->stop();
    link_.reset();
    auto joined = std::async(std::launch::async, [this] { thread_.join(); });
    if (joined.wait_for(std::chrono::seconds(5)) != std::future_status::ready) io_.stop();
    joined.wait();
  }

 private:
  boost::asio::io_context io_;
  server::status_board status_;
  std::shared_ptr<std::atomic<int>> opens_;
  std::shared_ptr<server::link_supervisor> link_;
  std::thread thread_;
  mutable std::mutex mutex_;
  std::vector<std::uint16_t> seqs_;
  int gaps_ = 0;
};

server::link_params quick(double silence_s = 60) {
  return {.silence_timeout_s = silence_s, .backoff_initial_s = 0.01, .backoff_max_s = 0.02};
}

}  // namespace

TEST(link_supervisor, counts_each_failed_open_and_retries_until_one_succeeds) {
  supervised s({test::script_open{boost::asio::error::connection_refused},
                test::script_open{boost::asio::error::connection_refused}, test::script_open{},
                test::script_bytes{frames(0, 50)}, test::script_silence{}},
               quick());
  ASSERT_TRUE(s.wait([](const auto& c) { return c.frames.frames == 50; }));
  const auto c = s.counters();
  EXPECT_EQ(c.open_failures, 2u);
  EXPECT_EQ(c.connects, 1u);
  EXPECT_EQ(c.link_downs, 0u);
  EXPECT_EQ(s.opens(), 3);
}

TEST(link_supervisor, silence_takes_the_link_down_and_the_reconnect_records_one_gap) {
  supervised s({test::script_open{}, test::script_bytes{frames(0, 50)}, test::script_silence{}, test::script_open{},
                test::script_bytes{frames(500, 50)}},
               quick(0.2));
  ASSERT_TRUE(s.wait([](const auto& c) { return c.frames.frames == 100 && c.gaps == 1; }));
  const auto c = s.counters();
  EXPECT_GE(c.silences, 1u);
  EXPECT_GE(c.link_downs, 1u);
  EXPECT_GT(c.gap_s, 0.0);
}

TEST(link_supervisor, a_read_error_takes_the_link_down_at_once_without_waiting_for_silence) {
  supervised s(
      {test::script_open{}, test::script_bytes{frames(0, 50)}, test::script_error{boost::asio::error::connection_reset},
       test::script_open{}, test::script_bytes{frames(500, 50)}, test::script_silence{}},
      quick(60));  // a silence would take a minute: only the error can explain a reconnect
  ASSERT_TRUE(s.wait([](const auto& c) { return c.frames.frames == 100; }));
  const auto c = s.counters();
  EXPECT_EQ(c.link_downs, 1u);
  EXPECT_EQ(c.silences, 0u);
  EXPECT_EQ(c.gaps, 1u);
  EXPECT_EQ(c.connects, 2u);
}

TEST(link_supervisor, the_end_of_the_stream_takes_the_link_down_and_it_is_reopened) {
  supervised s({test::script_open{}, test::script_bytes{frames(0, 30)}, test::script_error{boost::asio::error::eof},
                test::script_open{}, test::script_bytes{frames(300, 30)}, test::script_silence{}},
               quick(60));
  ASSERT_TRUE(s.wait([](const auto& c) { return c.frames.frames == 60; }));
  EXPECT_EQ(s.counters().link_downs, 1u);
  EXPECT_EQ(s.counters().gaps, 1u);
}

TEST(link_supervisor, a_late_read_of_a_closed_connection_is_ignored) {
  // The first connection's second read completes only after the reopen, with frames 1000..1049:
  // its generation is stale, so none of them may count.
  supervised s({test::script_open{}, test::script_bytes{frames(0, 50)}, test::script_late_bytes{frames(1000, 50)},
                test::script_open{}, test::script_bytes{frames(100, 50)}, test::script_silence{}},
               quick(0.2));
  ASSERT_TRUE(s.wait([](const auto& c) { return c.frames.frames == 100; }));
  s.stop();
  EXPECT_EQ(s.counters().frames.frames, 100u);
  for (std::uint16_t seq : s.seqs()) EXPECT_TRUE(seq < 50 || (seq >= 100 && seq < 150)) << seq;
}

TEST(link_supervisor, a_connection_that_opens_but_never_delivers_a_frame_counts_as_an_open_failure) {
  supervised s({test::script_open{}, test::script_silence{}, test::script_open{}, test::script_bytes{frames(0, 20)},
                test::script_silence{}},
               quick(0.2));
  ASSERT_TRUE(s.wait([](const auto& c) { return c.frames.frames == 20; }));
  const auto c = s.counters();
  EXPECT_EQ(c.open_failures, 1u);
  EXPECT_EQ(c.link_downs, 0u);  // it was never up
  EXPECT_EQ(c.gaps, 0u);        // nothing had arrived before: no gap
}
