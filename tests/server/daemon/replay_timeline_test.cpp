// `insoled run` replaying a recording: the record keeps the recording's own time at any
// speed, the end of the file finishes the replay, a loop continues the timeline, and time already
// stored is never stored twice.
#include <chrono>
#include <signal.h>
#include <thread>

#include <gtest/gtest.h>

#include "core/recording/recording_reader.hpp"
#include "core/recording/recording_writer.hpp"
#include "db/episode_store.hpp"
#include "tests/server/daemon/stored_record.hpp"
#include "tests/server/link/frame_script.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/process.hpp"
#include "tests/support/temp_dir.hpp"

using namespace insoled;
using namespace std::chrono_literals;

namespace {

constexpr double start_t_s = 1796544000;  // 2026-12-06T08:00:00Z

// `seconds` of the scripted day (3 s standing, 4 s walking, ...) as a recording that starts at
// start_t_s; `bad_row_at` > 0 puts a malformed row there.
std::string write_day(const test::temp_dir& dir, const std::string& name, double seconds, std::size_t bad_row_at = 0) {
  const auto path = dir.file(name);
  core::write_recording(path, test::scripted_recording(seconds, "2026-12-06T08:00:00Z"));  // start_t_s
  if (bad_row_at > 0) {  // the row of sample bad_row_at gets a letter for its first force
    std::ifstream in(path);
    std::string text((std::istreambuf_iterator<char>(in)), {}), out;
    std::size_t row = 0, pos = 0;
    for (std::size_t line_start = 0; line_start < text.size(); line_start = pos) {
      pos = text.find('\n', line_start) + 1;
      std::string line = text.substr(line_start, pos - line_start);
      if (line[0] >= '0' && line[0] <= '9' && row++ == bad_row_at) line = "x" + line;
      out += line;
    }
    std::ofstream(path, std::ios::trunc) << out;
  }
  return path;
}

std::vector<std::string> replay_args(const std::string& rec, const std::string& db_path, double speed) {
  return test::insoled_argv({"run", "--set", "http.port=0", "--set", "source.kind=replay", "--set",
                             "source.path=" + rec, "--set", "source.replay_speed=" + std::to_string(speed), "--set",
                             "storage.database=" + db_path, "--set", "summaries.valid_min_coverage_h=0"});
}

// Replays `rec` to its end and stops the daemon; its log.
std::string replay_to_end(const std::string& rec, const std::string& db_path, double speed) {
  test::child_process daemon(replay_args(rec, db_path, speed));
  EXPECT_TRUE(daemon.wait_for_stderr("link: finished", 60s)) << daemon.err();
  daemon.signal(SIGINT);
  EXPECT_EQ(daemon.wait(20s), 0) << daemon.err();
  return daemon.err();
}

test::stored_record read_store(const std::string& db_path) { return test::read_stored_record(db_path, start_t_s); }

// Every stored episode after the first starts where the one before it ends, or later.
void expect_no_overlap(const std::vector<core::episode>& eps) {
  for (std::size_t i = 1; i < eps.size(); ++i) EXPECT_GE(eps[i].start_t_s, eps[i - 1].end_t_s - 1e-6) << i;
}

}  // namespace

TEST(replay_timeline, a_replay_at_1x_and_at_100x_stores_the_same_record_to_the_sample) {
  test::temp_dir dir;
  const auto rec = write_day(dir, "day.csv", 5);  // 5 s: the 1x replay takes 5 s
  const auto db1 = dir.file("1x.db"), db100 = dir.file("100x.db");
  replay_to_end(rec, db1, 1);
  replay_to_end(rec, db100, 100);
  const auto a = read_store(db1), b = read_store(db100);
  ASSERT_FALSE(a.episodes.empty());
  EXPECT_DOUBLE_EQ(a.episodes.front().start_t_s, start_t_s);  // the `# start:` header, not the host's clock
  EXPECT_NEAR(a.episodes.back().end_t_s, start_t_s + 5, 1e-6);
  ASSERT_EQ(a.days.size(), 1u);
  EXPECT_NEAR(a.days.front().coverage_s, 5, 0.02);
  test::expect_same_record(a, b);
}

// The recording's header names its wearer: the replay takes the height (the sensor geometry) and
// the group (the patient model) from it, as an import does, not the configuration's 1.70 m
// healthy wearer.
TEST(replay_timeline, a_replay_stores_what_an_import_of_the_same_recording_stores) {
  test::temp_dir dir;
  const auto sim = test::run_insoled({"simulate", "trials", "--group", "patient", "--subjects", "1", "--trials", "3",
                                      "--seed", "4", "--out", dir.path().string()});
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  // The three trials one after another, as a short stretch of a day at 1.55 m.
  core::recording rec;
  for (const char* name : {"P01_T1.csv", "P01_T2.csv", "P01_T3.csv"}) {
    auto trial = core::read_recording(dir.file(name));
    if (rec.samples.empty()) rec.header = trial.header;
    const double offset_s = rec.samples.empty() ? 0 : rec.samples.back().t_s + 0.01;
    for (auto& s : trial.samples) {
      s.t_s += offset_s;
      rec.samples.push_back(s);
    }
  }
  ASSERT_EQ(rec.header.group, "patient");
  rec.header.height_m = 1.55;
  rec.header.start = "2026-12-06T08:00:00Z";  // start_t_s
  const auto path = dir.file("patient.csv");
  core::write_recording(path, rec);

  const auto replayed_db = dir.file("replayed.db"), imported_db = dir.file("imported.db");
  const auto log = replay_to_end(path, replayed_db, 1000);
  EXPECT_NE(log.find("wearer 1.55 m patient (the replayed recording's)"), std::string::npos) << log;
  const auto imported = test::run_insoled(
      {"import", path, "--set", "storage.database=" + imported_db, "--set", "summaries.valid_min_coverage_h=0"});
  ASSERT_EQ(imported.exit_code, 0) << imported.err;
  const auto a = read_store(replayed_db), b = read_store(imported_db);
  bool walked = false;
  for (const auto& e : a.episodes) walked |= e.st == core::state::walking;
  EXPECT_TRUE(walked);
  test::expect_same_record(a, b);
}

TEST(replay_timeline, the_end_of_the_file_finishes_the_replay_and_closes_the_episode_in_progress) {
  test::temp_dir dir;
  const auto rec = write_day(dir, "day.csv", 30);
  const auto db_path = dir.file("insoled.db");
  test::child_process daemon(replay_args(rec, db_path, 1000));
  ASSERT_TRUE(daemon.wait_for_stderr("link: finished (end of the recording)", 60s)) << daemon.err();
  // Closed at the end of the file, not at the stop: stored while the daemon still runs.
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  std::vector<core::episode> eps;
  while (std::chrono::steady_clock::now() < deadline) {
    try {
      eps = read_store(db_path).episodes;
    } catch (const std::exception&) {
    }
    if (!eps.empty() && eps.back().end_t_s >= start_t_s + 30 - 1e-6) break;
    std::this_thread::sleep_for(50ms);  // poll interval of the condition, not a wait for it
  }
  ASSERT_FALSE(eps.empty());
  EXPECT_NEAR(eps.back().end_t_s, start_t_s + 30, 1e-6);
  EXPECT_TRUE(eps.back().cut_short);
  daemon.signal(SIGINT);
  ASSERT_EQ(daemon.wait(20s), 0) << daemon.err();
  EXPECT_EQ(daemon.err().find("retrying"), std::string::npos) << daemon.err();  // never replayed again
  const auto after = read_store(db_path).episodes;                              // the stop added nothing
  ASSERT_EQ(after.size(), eps.size());
  EXPECT_DOUBLE_EQ(after.back().end_t_s, eps.back().end_t_s);
}

TEST(replay_timeline, a_looped_replay_continues_the_timeline_after_each_pass) {
  test::temp_dir dir;
  const auto rec = write_day(dir, "day.csv", 2);
  const auto db_path = dir.file("insoled.db");
  auto args = replay_args(rec, db_path, 100);
  args.insert(args.end(), {"--set", "source.replay_loop=true", "--set", "storage.checkpoint_interval_s=0.1"});
  test::child_process daemon(args);
  // At least three passes (6 s of recording time) stored or checkpointed.
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  double reached = 0;
  while (reached < start_t_s + 6 && std::chrono::steady_clock::now() < deadline) {
    try {
      db::store_options o;
      o.read_only = true;
      db::episode_store store(db_path, o);
      for (const auto& e : store.episodes_between(0, 1e12)) reached = std::max(reached, e.end_t_s);
      if (const auto open = store.in_progress()) reached = std::max(reached, open->end_t_s);
    } catch (const std::exception&) {
    }
    std::this_thread::sleep_for(50ms);  // poll interval of the condition, not a wait for it
  }
  daemon.signal(SIGINT);
  ASSERT_EQ(daemon.wait(20s), 0) << daemon.err();
  ASSERT_GE(reached, start_t_s + 6) << daemon.err();
  const auto s = read_store(db_path);
  ASSERT_FALSE(s.episodes.empty());
  EXPECT_DOUBLE_EQ(s.episodes.front().start_t_s, start_t_s);
  expect_no_overlap(s.episodes);
  // The passes follow one another with no hole and no overlap: covered time is wall time.
  const double span_s = s.episodes.back().end_t_s - s.episodes.front().start_t_s;
  ASSERT_EQ(s.days.size(), 1u);
  EXPECT_NEAR(s.days.front().coverage_s, span_s, 0.05);
  EXPECT_GE(span_s, 6);
}

TEST(replay_timeline, a_second_replay_of_the_same_day_stores_nothing_twice_and_says_so) {
  test::temp_dir dir;
  const auto rec = write_day(dir, "day.csv", 30);
  const auto db_path = dir.file("insoled.db");
  replay_to_end(rec, db_path, 1000);
  const auto first = read_store(db_path);
  const auto log = replay_to_end(rec, db_path, 1000);
  // The whole line's head: one "storage:" prefix, not two.
  EXPECT_NE(log.find(" warning: storage: not storing the episode 2026-12-06T08:00:00.00Z to "), std::string::npos)
      << log;
  EXPECT_NE(log.find("over time already in " + db_path), std::string::npos) << log;
  test::expect_same_record(read_store(db_path), first);
}

TEST(replay_timeline, a_recording_with_a_bad_row_is_reported_and_its_good_part_stored_once) {
  test::temp_dir dir;
  const auto rec = write_day(dir, "bad.csv", 20, 1000);  // the row of t_s = 10 s is malformed
  const auto db_path = dir.file("insoled.db");
  const auto log = replay_to_end(rec, db_path, 1000);
  EXPECT_NE(log.find("link: finished (" + rec + ":"), std::string::npos) << log;
  EXPECT_EQ(log.find("retrying"), std::string::npos) << log;
  const auto s = read_store(db_path);
  ASSERT_FALSE(s.episodes.empty());
  expect_no_overlap(s.episodes);
  EXPECT_NEAR(s.episodes.back().end_t_s, start_t_s + 10, 1e-6);
  ASSERT_EQ(s.days.size(), 1u);
  EXPECT_NEAR(s.days.front().coverage_s, 10, 0.02);
}

TEST(replay_timeline, an_empty_or_binary_replay_file_says_what_is_wrong_with_it) {
  test::temp_dir dir;
  const auto empty = dir.write("empty.csv", "");
  const auto binary = dir.write("binary.csv", std::string("\x7f"
                                                          "ELF\x02\x01\x01\0\0\0",
                                                          10));
  for (const auto& [rec, why] :
       {std::pair{empty, std::string("got an empty file")}, std::pair{binary, std::string("expected ")}}) {
    const auto log = replay_to_end(rec, dir.file("insoled.db"), 1);
    EXPECT_NE(log.find("link: finished (" + rec + ":1:"), std::string::npos) << log;
    EXPECT_NE(log.find(why), std::string::npos) << log;
    EXPECT_EQ(log.find("Invalid argument"), std::string::npos) << log;
  }
}
