// Replay of recordings and captures: the same input gives the same states, run after run.
#include <filesystem>
#include <fstream>

#include <boost/asio/io_context.hpp>
#include <gtest/gtest.h>

#include "config/daemon_config.hpp"
#include "core/insole/calibration.hpp"
#include "core/recording/recording_writer.hpp"
#include "core/wire/frame_encoder.hpp"
#include "server/link/capture_feed.hpp"
#include "server/link/paced_source.hpp"
#include "server/link/recording_feed.hpp"
#include "tests/server/link/frame_script.hpp"
#include "tests/server/link/link_harness.hpp"

using namespace insoled;

namespace {

std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("insoled_replay_test_" + std::to_string(::getpid()) + "_" + name);
}

// Replays `make_feed()` at 1000x until the end of the stream; the states published.
std::vector<core::state> replay_once(const std::function<std::unique_ptr<server::chunk_feed>()>& make_feed) {
  server::link_params params;
  test::link_harness h(
      [&](boost::asio::any_io_executor ex) {
        return std::make_unique<server::paced_source>(ex, make_feed(), 1.0 / (100 * 1000.0));
      },
      params);
  EXPECT_TRUE(h.wait([](const auto& s) { return s.link == server::link_state::finished; }));
  std::vector<core::state> out;
  for (const auto& p : h.samples()) out.push_back(p.state);
  return out;
}

}  // namespace

TEST(replay, a_recording_replays_to_the_same_states_every_time) {
  const auto path = temp_path("day.csv");
  {
    const core::calibration cal;
    core::recording rec;
    rec.header.height_m = 1.70;
    rec.header.has_state_column = false;
    for (std::uint64_t k = 0; k < 2500; ++k) {
      const auto f = test::scripted_frame(k);
      rec.samples.push_back({static_cast<double>(k) * 0.01, cal.to_newtons(f.adc), std::nullopt});
    }
    core::write_recording(path.string(), rec);
  }
  auto feed = [&] { return std::make_unique<server::recording_feed>(path.string(), config::frame_format::binary); };
  const auto first = replay_once(feed);
  const auto second = replay_once(feed);
  std::filesystem::remove(path);
  ASSERT_EQ(first.size(), 2500u);
  EXPECT_EQ(first, second);
  std::vector<core::raw_frame> frames;
  for (std::uint64_t k = 0; k < 2500; ++k) frames.push_back(test::scripted_frame(k));
  EXPECT_EQ(first, test::offline_states(frames, test::test_model(), core::classifier_method::tam));
}

TEST(replay, a_captured_stream_with_faults_replays_to_the_same_states_every_time) {
  const auto path = temp_path("capture.bin");
  const auto w = test::make_wire_segment(0, 3000, {}, 9);
  std::ofstream(path, std::ios::binary) << w.bytes;
  auto feed = [&] { return std::make_unique<server::capture_feed>(path.string(), config::frame_format::binary); };
  const auto first = replay_once(feed);
  const auto second = replay_once(feed);
  std::filesystem::remove(path);
  ASSERT_EQ(first.size(), w.delivered.size());
  EXPECT_EQ(first, second);
  EXPECT_EQ(first, test::offline_states(w.delivered, test::test_model(), core::classifier_method::tam));
}

TEST(replay, a_text_capture_with_bad_lines_gives_the_states_of_its_good_lines) {
  const auto path = temp_path("capture.txt");
  std::vector<core::raw_frame> frames;
  {
    std::ofstream out(path, std::ios::binary);
    for (std::uint64_t k = 0; k < 1200; ++k) {
      if (k % 97 == 50) out << "BT: reconnecting...\r\n";
      const auto f = test::scripted_frame(k);
      frames.push_back(f);
      out << core::encode_text_line(f);
    }
  }
  auto feed = [&] { return std::make_unique<server::capture_feed>(path.string(), config::frame_format::text); };
  server::link_params params;
  params.format = config::frame_format::text;
  params.backoff_initial_s = 10;
  test::link_harness h(
      [&](boost::asio::any_io_executor ex) {
        return std::make_unique<server::paced_source>(ex, feed(), 1.0 / (100 * 1000.0));
      },
      params);
  ASSERT_TRUE(h.wait([](const auto& s) { return s.link == server::link_state::finished; }));
  const auto st = h.status().snapshot(0);
  std::filesystem::remove(path);
  EXPECT_EQ(st.counters.frames.bad_lines, 12u);
  std::vector<core::state> got;
  for (const auto& p : h.samples()) got.push_back(p.state);
  EXPECT_EQ(got, test::offline_states(frames, test::test_model(), core::classifier_method::tam));
}

TEST(paced_source, hands_out_samples_at_their_period_not_as_fast_as_it_can) {
  const auto path = temp_path("paced.bin");
  const auto w = test::make_wire_segment(0, 50, {false, false, false}, 5);
  std::ofstream(path, std::ios::binary) << w.bytes;
  server::link_params params;
  params.backoff_initial_s = 10;
  const auto start = std::chrono::steady_clock::now();
  test::link_harness h(
      [&](boost::asio::any_io_executor ex) {
        return std::make_unique<server::paced_source>(
            ex, std::make_unique<server::capture_feed>(path.string(), config::frame_format::binary), 0.01);
      },
      params);
  ASSERT_TRUE(h.wait([](const auto& s) { return s.link == server::link_state::finished; }));
  const auto elapsed = std::chrono::steady_clock::now() - start;
  std::filesystem::remove(path);
  EXPECT_EQ(h.samples().size(), 50u);
  EXPECT_GE(elapsed, std::chrono::milliseconds(490));  // sample 49 is due 0.49 s after the first
}

namespace {

// Reads `path` through a paced_source at `period_s` into a 64 KiB buffer until its end: the bytes
// and the number of reads it took.
std::pair<std::string, std::size_t> read_paced(const std::filesystem::path& path, double period_s) {
  boost::asio::io_context io;
  server::paced_source src(
      io.get_executor(), std::make_unique<server::capture_feed>(path.string(), config::frame_format::binary), period_s);
  std::vector<std::uint8_t> buffer(65536);
  std::string got;
  std::size_t reads = 0;
  std::function<void()> read = [&] {
    src.async_read_some(buffer, [&](const boost::system::error_code& ec, std::size_t n) {
      if (ec) return;
      ++reads;
      got.append(reinterpret_cast<const char*>(buffer.data()), n);
      read();
    });
  };
  src.async_open([&](const boost::system::error_code& ec) {
    EXPECT_FALSE(ec);
    read();
  });
  io.run_for(std::chrono::seconds(30));
  return {got, reads};
}

}  // namespace

TEST(paced_source, a_fast_replay_hands_out_every_sample_due_in_one_read) {
  const auto fast_path = temp_path("fast.bin"), slow_path = temp_path("slow.bin");
  const auto fast_w = test::make_wire_segment(0, 2000, {false, false, false}, 5);
  const auto slow_w = test::make_wire_segment(0, 100, {false, false, false}, 5);
  std::ofstream(fast_path, std::ios::binary) << fast_w.bytes;
  std::ofstream(slow_path, std::ios::binary) << slow_w.bytes;
  const auto [fast, fast_reads] = read_paced(fast_path, 1e-5);  // 1000 times real time
  const auto [slow, slow_reads] = read_paced(slow_path, 2e-3);  // 5 times: a sample per wake-up
  std::filesystem::remove(fast_path);
  std::filesystem::remove(slow_path);
  EXPECT_EQ(fast, fast_w.bytes);
  EXPECT_EQ(slow, slow_w.bytes);
  // A millisecond's worth (100 samples) or more per wake-up, not one timer wait per sample.
  EXPECT_LE(fast_reads, 2000u / 50);
  EXPECT_GT(slow_reads, 10u);  // paced, not all at once (a late wake-up may find two due)
}
