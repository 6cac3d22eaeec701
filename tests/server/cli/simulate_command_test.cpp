// `insoled simulate trials|day|stream` end to end, through the built executable.
#include <algorithm>
#include <fcntl.h>
#include <fstream>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "core/recording/recording_reader.hpp"
#include "core/wire/binary_frame_parser.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/process.hpp"
#include "tests/support/tcp_listener.hpp"
#include "tests/support/temp_dir.hpp"

using namespace insoled;
using namespace std::chrono_literals;

namespace {

std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

// Waits until `fd` holds at least `bytes` unread (FIONREAD), at most 20 s; false when it did not.
bool wait_until_pending(int fd, int bytes) {
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  for (int pending = 0;;) {
    if (::ioctl(fd, FIONREAD, &pending) != 0) return false;
    if (pending >= bytes) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    pollfd p{fd, POLLIN, 0};
    ::poll(&p, 1, 1);  // returns at once while bytes come in; a tick while they do not
  }
}

}  // namespace

TEST(simulate_command, trials_writes_one_labelled_recording_per_trial) {
  const test::temp_dir tmp;
  const auto& dir = tmp.path();
  const auto r = test::run_insoled({"simulate", "trials", "--group", "patient", "--subjects", "2", "--trials", "2",
                                    "--seed", "4", "--out", dir.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"P01_T1.csv", "P01_T2.csv", "P02_T1.csv", "P02_T2.csv"}) {
    const auto rec = core::read_recording((dir / name).string());
    EXPECT_EQ(rec.header.group, "patient");
    ASSERT_TRUE(rec.header.height_m);
    ASSERT_GT(rec.samples.size(), 1000u);
    EXPECT_EQ(rec.samples.front().reference, core::state::standing);
    bool walked = false;
    for (const auto& s : rec.samples) walked |= s.reference == core::state::walking;
    EXPECT_TRUE(walked) << name;
  }
}

TEST(simulate_command, day_writes_the_recording_and_its_episodes) {
  const test::temp_dir tmp;
  const auto rec_path = tmp.file("day.csv"), ep_path = tmp.file("episodes.csv");
  const auto r = test::run_insoled({"simulate", "day", "--hours", "0.05", "--group", "healthy", "--seed", "2", "--out",
                                    rec_path, "--episodes", ep_path});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(core::read_recording(rec_path).samples.size(), 18000u);
  std::ifstream ep(ep_path);
  std::string line, last;
  std::getline(ep, line);
  EXPECT_EQ(line, "# insole-episodes: 1");
  while (std::getline(ep, line)) last = line;
  EXPECT_NE(last.find("180,"), std::string::npos) << last;  // the last episode ends at 180 s
}

TEST(simulate_command, stream_to_stdout_sends_parsable_binary_frames) {
  const auto r = test::run_insoled({"simulate", "stream", "--speed", "0", "--hours", "0.001", "--to", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(r.out.size(), 360u * 32u);
  core::binary_frame_parser parser;
  std::vector<core::raw_frame> frames;
  parser.feed({reinterpret_cast<const std::uint8_t*>(r.out.data()), r.out.size()}, frames);
  EXPECT_EQ(frames.size(), 360u);
  EXPECT_EQ(parser.counters().bytes_skipped, 0u);
}

TEST(simulate_command, stream_text_with_dropped_samples_leaves_seq_gaps) {
  const auto r = test::run_insoled({"simulate", "stream", "--format", "text", "--speed", "0", "--hours", "0.001",
                                    "--faults", "drop=0.5", "--to", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(lines(r.out), 100u);
  EXPECT_LT(lines(r.out), 260u);
}

TEST(simulate_command, bad_fault_spec_is_a_usage_error_on_one_line) {
  const auto r = test::run_insoled({"simulate", "stream", "--faults", "drop=2", "--to", "-"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(simulate_command, stream_stops_cleanly_on_sigterm_and_on_a_closed_pipe) {
  test::child_process paced(test::insoled_argv({"simulate", "stream", "--to", "/dev/null"}));
  ASSERT_TRUE(paced.wait_for_stderr("sending binary frames to device /dev/null at 1x real time", 20s)) << paced.err();
  paced.signal(SIGTERM);
  EXPECT_EQ(paced.wait(20s), 0) << paced.err();
  EXPECT_NE(paced.err().find("stopped after"), std::string::npos) << paced.err();
  const std::string bin = INSOLED_BINARY;
  const auto pipe = test::run_process(
      {"/bin/bash", "-c", bin + " simulate stream --speed 0 --to - | head -c 100 >/dev/null; echo rc=${PIPESTATUS[0]}"},
      {}, std::chrono::seconds(20));
  EXPECT_NE(pipe.out.find("rc=0"), std::string::npos) << pipe.out << pipe.err;
}

// The reader of a pty stops reading (a stalled Bluetooth stack): the stream fills it and waits;
// SIGTERM still stops it at once, and stdout's flags are as they were.
TEST(simulate_command, stream_into_a_full_pty_stops_on_sigterm) {
  int master = -1, slave = -1;
  ASSERT_EQ(::openpty(&master, &slave, nullptr, nullptr, nullptr), 0);
  termios raw{};
  ASSERT_EQ(::tcgetattr(slave, &raw), 0);
  ::cfmakeraw(&raw);
  ASSERT_EQ(::tcsetattr(slave, TCSANOW, &raw), 0);
  const int flags_before = ::fcntl(master, F_GETFL);

  test::child_process stream(test::insoled_argv({"simulate", "stream", "--speed", "0", "--to", "-"}), master);
  ASSERT_TRUE(stream.wait_for_stderr("sending binary frames to stdout as fast as it takes them", 20s)) << stream.err();
  // Full: the slave's line discipline holds its 4 KiB, the pty's buffers behind it fill within
  // the same write, and the stream waits for room that never comes.
  ASSERT_TRUE(wait_until_pending(slave, 4095)) << stream.err();
  stream.signal(SIGTERM);
  EXPECT_EQ(stream.wait(20s), 0) << stream.err();
  EXPECT_NE(stream.err().find("stopped after"), std::string::npos) << stream.err();
  EXPECT_EQ(::fcntl(master, F_GETFL), flags_before);
  ::close(master);
  ::close(slave);
}

TEST(simulate_command, stream_to_a_tcp_peer_sends_every_frame_and_stops_on_sigterm_when_the_peer_stops_reading) {
  {
    const test::tcp_listener l;
    test::child_process stream(test::insoled_argv({"simulate", "stream", "--speed", "0", "--hours", "0.001", "--to",
                                                   "tcp://127.0.0.1:" + std::to_string(l.port)}));
    const int conn = l.accept_one(20000);
    ASSERT_GE(conn, 0) << stream.err();
    std::string got;
    char buf[4096];
    for (ssize_t n; (n = ::read(conn, buf, sizeof buf)) > 0;) got.append(buf, static_cast<std::size_t>(n));
    ::close(conn);
    EXPECT_EQ(stream.wait(20s), 0) << stream.err();
    EXPECT_EQ(got.size(), 360u * 32u);
    EXPECT_NE(stream.err().find("sending binary frames to tcp tcp://127.0.0.1:"), std::string::npos) << stream.err();
  }
  // A peer that accepts and never reads: its small buffer fills, the stream waits, SIGTERM stops it.
  const test::tcp_listener l(4096);
  test::child_process stream(
      test::insoled_argv({"simulate", "stream", "--speed", "0", "--to", "tcp://127.0.0.1:" + std::to_string(l.port)}));
  const int conn = l.accept_one(20000);
  ASSERT_GE(conn, 0) << stream.err();
  ASSERT_TRUE(wait_until_pending(conn, 4096)) << stream.err();
  stream.signal(SIGTERM);
  EXPECT_EQ(stream.wait(20s), 0) << stream.err();
  EXPECT_NE(stream.err().find("stopped after"), std::string::npos) << stream.err();
  ::close(conn);
}
