// `insoled run` as a process, storing: the cleaning rules and the summaries' validity of the
// configuration reach the stored record, and with storage.raw_samples every classified sample is
// kept, with its gaps, in rows of a minute that decode back.
#include <chrono>
#include <signal.h>
#include <thread>

#include <gtest/gtest.h>

#include "db/episode_store.hpp"
#include "tests/server/daemon/daemon_log.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/temp_dir.hpp"

using namespace insoled;
using test::classified_in;
using namespace std::chrono_literals;

namespace {

std::size_t stored_episodes(const std::string& path) {
  try {
    db::store_options o;
    o.read_only = true;
    return db::episode_store(path, o).episodes_between(0, 1e12).size();
  } catch (const std::exception&) {
    return 0;  // not created (or migrated) yet by the daemon's storage thread
  }
}

}  // namespace

TEST(daemon_storage, configured_rules_shape_the_record_and_raw_samples_keep_every_sample) {
  test::temp_dir dir;
  const std::string db_path = dir.file("insoled.db");
  // Silences of 0.5 s about every second: with max_gap_inside_s = 0.2 each one ends an episode
  // (by default they would stay inside, as gap_s).
  test::child_process daemon(test::insoled_argv(
      {"run", "--set", "http.port=0", "--set", "storage.database=" + db_path, "--set", "source.faults=silence=1:0.5",
       "--set", "episodes.max_gap_inside_s=0.2", "--set", "summaries.valid_min_coverage_h=0", "--set",
       "storage.raw_samples=true", "--set", "storage.checkpoint_interval_s=0.5"}));
  ASSERT_TRUE(daemon.wait_for_stderr("link: up", 30s)) << daemon.err();
  EXPECT_NE(daemon.err().find("gap inside 0.2 s; a day is valid from 0 h"), std::string::npos) << daemon.err();
  EXPECT_NE(daemon.err().find("keeping raw samples for 7 days"), std::string::npos) << daemon.err();
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (stored_episodes(db_path) < 2 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(50ms);  // poll interval of the condition, not a wait for it
  ASSERT_GE(stored_episodes(db_path), 2u) << daemon.err();
  daemon.signal(SIGINT);
  ASSERT_EQ(daemon.wait(20s), 0) << daemon.err();
  const auto classified = classified_in(daemon.err());
  ASSERT_GT(classified, 0u) << daemon.err();

  db::episode_store store(db_path);
  const auto episodes = store.episodes_between(0, 1e12);
  for (const auto& e : episodes) {
    EXPECT_EQ(e.gap_s, 0) << "a hole longer than max_gap_inside_s stayed inside an episode";
  }
  const auto day = core::time_zone::utc().local_date(episodes.front().start_t_s);
  const auto days = store.summaries_between(day, core::next_day(day));
  ASSERT_FALSE(days.empty());
  EXPECT_TRUE(days.front().valid);  // a few seconds of data, valid from 0 h

  const auto raw = store.raw_samples_between(0, 1e12);
  EXPECT_EQ(raw.size(), classified);
  std::size_t holes = 0;
  for (std::size_t i = 1; i < raw.size(); ++i) {
    ASSERT_GT(raw[i].t_s, raw[i - 1].t_s) << i;
    holes += raw[i].t_s - raw[i - 1].t_s > 0.3 ? 1 : 0;
  }
  EXPECT_GE(holes, 2u);  // the silences are in the raw samples' times
  std::size_t loaded = 0;
  for (const auto& s : raw) loaded += s.adc[4] > 0 ? 1 : 0;  // left heel
  EXPECT_GT(loaded, 0u);
  EXPECT_EQ(store.db().pragma("integrity_check"), "ok");
}
