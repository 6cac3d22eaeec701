#include "db/episode_writer.hpp"

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <fcntl.h>
#include <mutex>
#include <random>
#include <signal.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include <gtest/gtest.h>

#include "core/daily/episode_builder.hpp"
#include "db/episode_recorder.hpp"
#include "db/sqlite_error.hpp"
#include "db/statement.hpp"
#include "tests/db/writer_test_support.hpp"
#include "tests/support/temp_dir.hpp"

using namespace insoled;
using core::state;
using test::fast_options;
using test::log_lines;
using test::wait_for;

namespace {

constexpr double t0 = 1'780'000'000.0;

core::episode ep(state st, double a, double b) {
  core::episode e;
  e.st = st;
  e.start_t_s = a;
  e.end_t_s = b;
  e.classifier = "ann";
  return e;
}

std::size_t stored(const std::string& path) {
  db::episode_store s(path);
  return s.episodes_between(0, 1e12).size();
}

}  // namespace

TEST(episode_writer, writes_what_is_submitted_and_keeps_summaries_current) {
  test::temp_dir dir;
  const auto path = dir.file("a.db");
  log_lines log;
  auto o = fast_options(log);
  o.tz = core::time_zone::utc();
  {
    db::episode_writer w(path, o);
    for (int i = 0; i < 100; ++i) {
      core::builder_step step;
      step.closed = ep(i % 2 ? state::walking : state::standing, t0 + i * 10, t0 + i * 10 + 10);
      EXPECT_TRUE(w.submit(step));
      EXPECT_TRUE(w.checkpoint(ep(state::standing, t0 + i * 10 + 10, t0 + i * 10 + 11)));
    }
    EXPECT_TRUE(w.flush(10));
    EXPECT_EQ(w.stats().committed, w.stats().accepted);
    EXPECT_EQ(w.stats().failures, 0u);
  }
  db::episode_store s(path);
  EXPECT_EQ(s.episodes_between(0, 1e12).size(), 101u);  // the last checkpoint recovered, cut short
  const auto day = core::time_zone::utc().local_date(t0);
  const auto sums = s.summaries_between(day, day);
  ASSERT_EQ(sums.size(), 1u);
  EXPECT_DOUBLE_EQ(sums[0].walking_s, 500);
}

TEST(episode_writer, locked_database_is_retried_and_nothing_is_damaged) {
  test::temp_dir dir;
  const auto path = dir.file("a.db");
  log_lines log;
  db::episode_writer w(path, fast_options(log));
  w.submit(db::store_item{ep(state::standing, t0, t0 + 10)});
  ASSERT_TRUE(w.flush(10));

  db::connection other(path);  // another process's connection holding the write lock
  other.exec("BEGIN EXCLUSIVE");
  w.submit(db::store_item{ep(state::walking, t0 + 10, t0 + 20)});
  ASSERT_TRUE(wait_for([&] { return w.stats().failures >= 2; }));
  EXPECT_TRUE(log.contains("locked by another process"));
  EXPECT_TRUE(log.contains("retrying"));
  other.exec("ROLLBACK");
  ASSERT_TRUE(w.flush(10));
  EXPECT_FALSE(w.stats().failing);
  EXPECT_TRUE(wait_for([&] { return log.contains("again after"); }));
  EXPECT_EQ(other.pragma("integrity_check"), "ok");
  EXPECT_EQ(stored(path), 2u);
}

TEST(episode_writer, full_disk_is_reported_and_stored_data_stays_intact) {
  test::temp_dir dir;
  const auto path = dir.file("a.db");
  log_lines log;
  auto o = fast_options(log);
  o.store.max_size_bytes =
      160 * 1024;  // the schema (about 25 pages of 4 KiB) and the episodes fit; 320 KB of raw minutes do not
  {
    db::episode_writer w(path, o);
    for (int i = 0; i < 20; ++i) w.submit(db::store_item{ep(state::standing, t0 + i, t0 + i + 1)});
    ASSERT_TRUE(w.flush(10));
    for (int m = 0; m < 40; ++m)
      w.submit(db::store_item{db::raw_minute{static_cast<std::int64_t>(t0) + m * 60, t0 + m * 60, 6000,
                                             std::vector<std::byte>(8000, std::byte{1})}});
    ASSERT_TRUE(wait_for([&] { return w.stats().failures >= 2; }));
    EXPECT_TRUE(log.contains("[disk full]"));
    EXPECT_FALSE(w.flush(0.05));
  }  // gives up at shutdown, with an error line
  EXPECT_TRUE(log.contains("giving up at shutdown"));
  db::episode_store s(path);
  EXPECT_EQ(s.db().pragma("integrity_check"), "ok");
  EXPECT_EQ(s.episodes_between(0, 1e12).size(), 20u);
}

TEST(episode_writer, read_only_file_is_retried_and_nothing_is_damaged) {
  test::temp_dir dir;
  const auto path = dir.file("a.db");
  {
    db::episode_store s(path);
    s.write(std::vector<db::store_item>{ep(state::standing, t0, t0 + 10)});
  }
  // Root ignores permission bits; the immutable attribute stops root too, where supported.
  ::chmod(path.c_str(), 0444);
  const bool immutable = std::system(("chattr +i '" + path + "' 2>/dev/null").c_str()) == 0;
  const int fd = ::open(path.c_str(), O_RDWR);
  if (fd >= 0) {
    ::close(fd);
    ::chmod(path.c_str(), 0644);
    GTEST_SKIP() << "cannot make a file read-only here (root without chattr)";
  }
  log_lines log;
  {
    db::episode_writer w(path, fast_options(log));
    w.submit(db::store_item{ep(state::walking, t0 + 10, t0 + 20)});
    ASSERT_TRUE(wait_for([&] { return w.stats().failures >= 2; }));
    EXPECT_TRUE(log.contains("cannot write 1 items"));
    if (immutable) {
      EXPECT_EQ(std::system(("chattr -i '" + path + "'").c_str()), 0);
    }
    ::chmod(path.c_str(), 0644);
    ASSERT_TRUE(w.flush(10));
  }
  db::episode_store s(path);
  EXPECT_EQ(s.db().pragma("integrity_check"), "ok");
  EXPECT_EQ(s.episodes_between(0, 1e12).size(), 2u);
}

TEST(episode_writer, full_queue_refuses_and_counts) {
  test::temp_dir dir;
  log_lines log;
  auto o = fast_options(log);
  o.queue_capacity = 4;
  o.max_batch_delay_s = 1;  // the thread sits on its first batch for a while
  db::episode_writer w(dir.file("a.db"), o);
  int refused = 0;
  for (int i = 0; i < 100; ++i) refused += w.submit(db::store_item{core::gap{t0 + i, t0 + i + 0.5}}) ? 0 : 1;
  EXPECT_GT(refused, 0);
  EXPECT_EQ(w.stats().rejected, static_cast<std::uint64_t>(refused));
  EXPECT_TRUE(w.flush(10));
  EXPECT_TRUE(wait_for([&] { return log.contains("queue full"); }));
}

// The child: a live stream at 100 Hz in wall-clock time through the daemon's recorder
// (checkpoint every 0.5 s), until killed.
[[noreturn]] void run_child(const std::string& path) {
  db::writer_options o;
  o.max_batch_delay_s = 0.05;
  db::episode_writer w(path, o);
  db::episode_recorder rec(w, {}, "ann", 0.5);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < give_up) {
    core::classified_sample s;
    s.t_s = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    s.st = static_cast<long>(s.t_s / 1.3) % 2 ? state::walking : state::off_feet;  // flips as a stress
    s.st = static_cast<long>(s.t_s / 4.0) % 2 ? state::walking : s.st;
    s.confidence = 0.8;
    rec.push(s);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::_exit(3);
}

TEST(episode_writer, kill_9_during_ingest_loses_at_most_the_last_seconds) {
  test::temp_dir dir;
  const auto path = dir.file("kill.db");
  std::mt19937 rng(6);
  std::uniform_int_distribution<int> run_ms(1500, 2500);
  double worst_loss_s = 0;
  for (int round = 0; round < 5; ++round) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) run_child(path);
    std::this_thread::sleep_for(std::chrono::milliseconds(run_ms(rng)));
    ASSERT_EQ(::kill(pid, SIGKILL), 0);
    const double killed_t = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status));

    db::episode_store s(path);
    EXPECT_EQ(s.db().pragma("integrity_check"), "ok");
    const auto eps = s.episodes_between(0, 1e12);
    ASSERT_FALSE(eps.empty());
    for (std::size_t i = 1; i < eps.size(); ++i) EXPECT_LE(eps[i - 1].end_t_s, eps[i].start_t_s + 1e-6);
    EXPECT_TRUE(s.recovered()) << "round " << round;
    EXPECT_TRUE(eps.back().cut_short);
    // Checkpoints every 0.5 s, commits within 0.05 s: 3 s leaves room for a loaded CI machine
    // and is still well inside the promised 5 s.
    EXPECT_GE(eps.back().end_t_s, killed_t - 3.0) << "round " << round;
    worst_loss_s = std::max(worst_loss_s, killed_t - eps.back().end_t_s);
  }
  RecordProperty("worst_loss_s", std::to_string(worst_loss_s));
}

TEST(episode_writer, close_gives_up_within_the_shutdown_timeout_and_counts_what_was_lost) {
  log_lines log;
  auto o = fast_options(log);
  o.shutdown_timeout_s = 0.3;
  db::episode_writer w("/nonexistent/dir/a.db", o);  // every open fails
  ASSERT_TRUE(w.submit(db::store_item{ep(state::standing, t0, t0 + 10)}));
  const auto start = std::chrono::steady_clock::now();
  w.close();
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(3));
  EXPECT_EQ(w.stats().committed, 0u);
  EXPECT_EQ(w.stats().accepted, 1u);
  EXPECT_TRUE(log.contains("giving up at shutdown, 1 items not stored"));
  EXPECT_FALSE(w.submit(db::store_item{ep(state::walking, t0 + 10, t0 + 20)}));  // closed
}

TEST(episode_writer, open_at_start_throws_for_a_database_that_cannot_be_opened) {
  log_lines log;
  auto o = fast_options(log);
  o.open_at_start = true;
  EXPECT_THROW(db::episode_writer("/nonexistent/dir/a.db", o), db::sqlite_error);
}
