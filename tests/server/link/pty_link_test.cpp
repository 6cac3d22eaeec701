// The serial source through a real pseudo-terminal pair: frames with garbage, bad CRCs and lost
// samples, then a hang-up and a reopen of the same path (as /dev/rfcomm0 comes back).
#include <fcntl.h>
#include <filesystem>
#include <pty.h>
#include <string>
#include <unistd.h>

#include <gtest/gtest.h>

#include "config/model_file.hpp"
#include "server/link/serial_source.hpp"
#include "tests/server/link/frame_script.hpp"
#include "tests/server/link/link_harness.hpp"

using namespace insoled;
using namespace std::chrono_literals;

namespace {

// One pseudo-terminal pair, reachable through a symlink that the test points at it.
struct pty_pair {
  int master = -1, slave = -1;
  std::string slave_path;
  pty_pair() {
    if (::openpty(&master, &slave, nullptr, nullptr, nullptr) != 0) throw std::runtime_error("openpty");
    slave_path = ::ttyname(slave);
  }
  void hang_up() {
    if (master >= 0) ::close(master);
    if (slave >= 0) ::close(slave);
    master = slave = -1;
  }
  ~pty_pair() { hang_up(); }
  void write_all(const std::string& bytes) const {
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::write(master, bytes.data() + done, std::min<std::size_t>(4096, bytes.size() - done));
      if (n <= 0) throw std::runtime_error("write to pty master failed");
      done += static_cast<std::size_t>(n);
    }
  }
};

void point(const std::filesystem::path& link, const std::string& target) {
  const auto tmp = link.string() + ".new";
  std::filesystem::remove(tmp);
  std::filesystem::create_symlink(target, tmp);
  std::filesystem::rename(tmp, link);  // atomic: the daemon sees the old or the new device
}

// The link reading the serial device at `path` (a symlink the test points at a pty), reopening it
// after a hang-up with a backoff from backoff_initial_s to backoff_max_s. `m` must outlive it.
test::link_harness serial_harness(std::string path, double backoff_initial_s, double backoff_max_s,
                                  const core::model& m, core::classifier_method method) {
  server::link_params params;
  params.silence_timeout_s = 5;
  params.backoff_initial_s = backoff_initial_s;
  params.backoff_max_s = backoff_max_s;
  return test::link_harness(
      [path](boost::asio::any_io_executor ex) { return std::make_unique<server::serial_source>(ex, path, 115200); },
      params, m, method);
}

// The whole scenario with model `m` and `method`; the states it published, checked against
// classify_recording on the same frames. Returns how many were walking and off feet.
std::pair<std::size_t, std::size_t> hang_up_and_reopen(const core::model& m, core::classifier_method method) {
  const auto link_path = std::filesystem::temp_directory_path() / ("insoled_pty_test_" + std::to_string(::getpid()));
  auto first = std::make_unique<pty_pair>();
  point(link_path, first->slave_path);

  auto h = serial_harness(link_path.string(), 0.02, 0.2, m, method);
  EXPECT_TRUE(h.wait([](const auto& s) { return s.counters.connects == 1; }));

  // 3000 samples (30 s of device time) with faults, then the hang-up.
  const auto a = test::make_wire_segment(0, 3000, {}, 1);
  first->write_all(a.bytes);
  EXPECT_TRUE(h.wait([&](const auto& s) { return test::all_published(s, a.delivered.size(), h.lag_samples()); }))
      << h.status().snapshot(0).samples << " of " << a.delivered.size();
  // The device goes away (as /dev/rfcomm0 does), then hangs up. The path must not keep naming the
  // closed pty: its /dev/pts number is free again, and another process (a test running in
  // parallel) may get it, and the reconnect would read that process's pty.
  point(link_path, link_path.string() + ".gone");
  first->hang_up();
  EXPECT_TRUE(h.wait([](const auto& s) { return s.counters.link_downs == 1; }));

  // The device comes back on a new pty behind the same path; 10 s passed, its clock ran on.
  auto second = std::make_unique<pty_pair>();
  point(link_path, second->slave_path);
  EXPECT_TRUE(h.wait([](const auto& s) { return s.counters.connects == 2; }));
  const auto b = test::make_wire_segment(4000, 2000, {}, 2);
  second->write_all(b.bytes);
  const auto total = a.delivered.size() + b.delivered.size();
  EXPECT_TRUE(h.wait([&](const auto& s) { return test::all_published(s, total, h.lag_samples()); }))
      << h.status().snapshot(0).counters.frames.frames << " frames of " << total;

  const auto st = h.status().snapshot(0);
  h.stop();
  std::filesystem::remove(link_path);

  EXPECT_EQ(st.counters.frames.frames, total);
  EXPECT_EQ(st.counters.frames.crc_errors, a.corrupted + b.corrupted);
  EXPECT_EQ(st.counters.frames.lost_samples, a.lost + b.lost);
  EXPECT_EQ(st.counters.frames.bytes_skipped,
            a.garbage_bytes + b.garbage_bytes + core::binary_frame_size * (a.corrupted + b.corrupted));
  EXPECT_EQ(st.counters.link_downs, 1u);
  EXPECT_EQ(st.counters.gaps, 1u);
  EXPECT_GT(st.counters.gap_s, 0.0);
  EXPECT_GT(a.corrupted, 0u);
  EXPECT_GT(a.lost, a.corrupted);
  EXPECT_GT(a.garbage_bytes, 0u);

  // The states match the classifier run offline on the same frames; time stamps only go forward.
  auto frames = a.delivered;
  frames.insert(frames.end(), b.delivered.begin(), b.delivered.end());
  const auto expected = test::offline_states(frames, m, method);
  const auto c = test::compare_with_offline(h.samples(), expected);
  EXPECT_FALSE(c.sizes_differ);
  EXPECT_EQ(c.mismatches, 0u);
  EXPECT_TRUE(c.times_increase);
  EXPECT_GE(c.gaps, 2u);
  return {c.walking, c.off_feet};
}

}  // namespace

TEST(pty_link, reconnects_after_a_hang_up_counts_every_fault_and_matches_the_offline_classifier) {
  const auto [walking, off_feet] = hang_up_and_reopen(test::test_model(), core::classifier_method::tam);
  EXPECT_GT(walking, 5000u / 5);  // the script walks 4 s of every 11
  EXPECT_GT(off_feet, 5000u / 10);
}

TEST(pty_link, the_default_ann_model_gives_the_offline_states_through_a_hang_up_too) {
  hang_up_and_reopen(config::load_model(INSOLED_SOURCE_DIR "/models/healthy.json"), core::classifier_method::ann);
}

TEST(pty_link, fifty_hang_ups_give_fifty_reconnects_every_gap_recorded_and_no_sample_twice) {
  // RELIABILITY.md, "Serial link": /dev/rfcomm0 going away and coming back 50 times in a stream.
  constexpr int hang_ups = 50;
  constexpr std::uint64_t segment_n = 300, skipped_n = 200;  // 3 s of samples, then 2 s unseen
  const auto link_path = std::filesystem::temp_directory_path() / ("insoled_pty_fifty_" + std::to_string(::getpid()));
  auto device = std::make_unique<pty_pair>();
  point(link_path, device->slave_path);
  const auto model = test::test_model();
  auto h = serial_harness(link_path.string(), 0.01, 0.05, model, core::classifier_method::tam);

  std::vector<core::raw_frame> sent;
  std::uint64_t corrupted = 0, lost = 0, garbage = 0;
  for (int i = 0; i <= hang_ups; ++i) {
    ASSERT_TRUE(h.wait([&](const auto& s) { return s.counters.connects == static_cast<std::uint64_t>(i) + 1; }))
        << "reconnect " << i;
    const auto seg =
        test::make_wire_segment(static_cast<std::uint64_t>(i) * (segment_n + skipped_n), segment_n, {}, i + 1);
    device->write_all(seg.bytes);
    sent.insert(sent.end(), seg.delivered.begin(), seg.delivered.end());
    corrupted += seg.corrupted, lost += seg.lost, garbage += seg.garbage_bytes;
    ASSERT_TRUE(h.wait([&](const auto& s) { return test::all_published(s, sent.size(), h.lag_samples()); }))
        << "segment " << i;
    if (i == hang_ups) break;
    point(link_path, link_path.string() + ".gone");
    device->hang_up();
    ASSERT_TRUE(h.wait([&](const auto& s) { return s.counters.link_downs == static_cast<std::uint64_t>(i) + 1; }))
        << "hang-up " << i;
    device = std::make_unique<pty_pair>();
    point(link_path, device->slave_path);
  }
  const auto st = h.status().snapshot(0);
  h.stop();
  std::filesystem::remove(link_path);

  EXPECT_EQ(st.counters.connects, static_cast<std::uint64_t>(hang_ups) + 1);
  EXPECT_EQ(st.counters.link_downs, static_cast<std::uint64_t>(hang_ups));
  EXPECT_EQ(st.counters.gaps, static_cast<std::uint64_t>(hang_ups));  // one per hang-up, none else
  EXPECT_EQ(st.counters.frames.frames, sent.size());
  EXPECT_EQ(st.counters.frames.crc_errors, corrupted);
  EXPECT_EQ(st.counters.frames.lost_samples, lost);
  // No sample published twice or out of order, and the states are the offline classifier's.
  const auto c =
      test::compare_with_offline(h.samples(), test::offline_states(sent, model, core::classifier_method::tam));
  EXPECT_FALSE(c.sizes_differ);
  EXPECT_EQ(c.mismatches, 0u);
  EXPECT_TRUE(c.times_increase);
  EXPECT_GE(c.gaps, static_cast<std::size_t>(hang_ups));
}
