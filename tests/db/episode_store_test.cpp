#include "db/episode_store.hpp"

#include <cmath>
#include <cstdlib>
#include <ctime>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "core/daily/time_zone.hpp"
#include "db/raw_minute_codec.hpp"
#include "db/schema.hpp"
#include "db/sqlite_error.hpp"
#include "db/statement.hpp"
#include "db/store_reader.hpp"
#include "db/time_zone_file.hpp"
#include "db/transaction.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/test_episode.hpp"

using namespace insoled;
using core::state;

namespace {

core::episode ep(state st, double a, double b, long steps = 0) {
  return ::insoled::test::test_episode(st, a, b, steps);
}

std::int64_t count(db::connection& c, const std::string& table) {
  db::statement st(c, "SELECT count(*) FROM " + table);
  st.step();
  return st.column_int64(0);
}

constexpr double t0 = 1'780'000'000.0;

// A file left at schema `version` by an older program: one walking episode of 100 steps by "tam",
// plus what `more_sql` inserts.
void make_old_file(const std::string& path, int version, const std::string& more_sql = "") {
  db::connection c(path);
  db::migrate(c, version);
  c.exec(
      "INSERT INTO episodes (state, start_t_s, end_t_s, steps, classifier, mean_confidence, gap_s, cut_short) "
      "VALUES (1, 100.0, 160.0, 100, 'tam', 0.9, 0, 0)");
  if (!more_sql.empty()) c.exec(more_sql);
  EXPECT_EQ(c.user_version(), version);
}

}  // namespace

TEST(episode_store, fresh_file_is_at_the_latest_version_in_wal_mode) {
  test::temp_dir dir;
  db::episode_store store(dir.file("a.db"));
  EXPECT_EQ(store.db().user_version(), db::schema_version);
  EXPECT_EQ(store.db().pragma("journal_mode"), "wal");
  EXPECT_EQ(store.db().pragma("integrity_check"), "ok");
  EXPECT_FALSE(store.recovered());
}

TEST(episode_store, migrates_a_version_1_file_in_place) {
  test::temp_dir dir;
  const auto path = dir.file("old.db");
  make_old_file(path, 1);
  db::episode_store store(path);
  EXPECT_EQ(store.db().user_version(), db::schema_version);
  const auto eps = store.episodes_between(0, 1000);
  ASSERT_EQ(eps.size(), 1u);
  EXPECT_EQ(eps[0].classifier, "tam");
  EXPECT_EQ(eps[0].steps, 100);
  EXPECT_EQ(count(store.db(), "daily_summaries"), 0);
  EXPECT_EQ(store.db().pragma("integrity_check"), "ok");
}

TEST(episode_store, refuses_a_file_newer_than_the_program) {
  test::temp_dir dir;
  const auto path = dir.file("new.db");
  {
    db::connection c(path);
    c.set_user_version(db::schema_version + 1);
  }
  EXPECT_THROW(db::episode_store{path}, std::runtime_error);
}

TEST(transaction, rolls_back_in_the_destructor_unless_committed) {
  db::connection c(":memory:");
  c.exec("CREATE TABLE t (x INTEGER)");
  {
    db::transaction tx(c);
    c.exec("INSERT INTO t VALUES (1)");
  }
  EXPECT_EQ(count(c, "t"), 0);
  {
    db::transaction tx(c);
    c.exec("INSERT INTO t VALUES (2)");
    tx.commit();
  }
  EXPECT_EQ(count(c, "t"), 1);
  try {
    db::transaction tx(c);
    c.exec("INSERT INTO t VALUES (3)");
    c.exec("INSERT INTO nowhere VALUES (4)");
    tx.commit();
  } catch (const db::sqlite_error&) {
  }
  EXPECT_EQ(count(c, "t"), 1);
}

TEST(episode_store, write_is_all_or_nothing) {
  test::temp_dir dir;
  db::episode_store store(dir.file("a.db"));
  auto bad = ep(state::walking, t0 + 10, t0 + 5);  // end before start violates a CHECK
  const std::vector<db::store_item> items{ep(state::standing, t0, t0 + 10), bad};
  EXPECT_THROW(store.write(items), db::sqlite_error);
  EXPECT_TRUE(store.episodes_between(0, 1e10).empty());
}

TEST(episode_store, episodes_and_gaps_round_trip_by_time_range) {
  test::temp_dir dir;
  db::episode_store store(dir.file("a.db"));
  auto cut = ep(state::off_feet, t0 + 30, t0 + 40);
  cut.cut_short = true;
  cut.gap_s = 2.5;
  cut.faulty_sensors = 1 << 4;  // data quality: l_heel had a fault declared
  const std::vector<db::store_item> items{ep(state::standing, t0, t0 + 10), ep(state::walking, t0 + 10, t0 + 30, 40),
                                          cut, core::gap{t0 + 40, t0 + 100}};
  store.write(items);
  const auto all = store.episodes_between(t0, t0 + 1000);
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[1].st, state::walking);
  EXPECT_EQ(all[1].steps, 40);
  EXPECT_DOUBLE_EQ(all[1].mean_confidence, 0.875);
  EXPECT_TRUE(all[2].cut_short);
  EXPECT_DOUBLE_EQ(all[2].gap_s, 2.5);
  EXPECT_EQ(all[2].faulty_sensors, 1 << 4);
  EXPECT_EQ(all[1].faulty_sensors, 0);
  const auto mid = store.episodes_between(t0 + 15, t0 + 31);  // the walk (overlapping) and the cut one
  ASSERT_EQ(mid.size(), 2u);
  EXPECT_EQ(mid[0].st, state::walking);
  ASSERT_EQ(store.gaps_between(t0, t0 + 1000).size(), 1u);
  store.write(items);  // appending the same again changes nothing
  EXPECT_EQ(store.episodes_between(t0, t0 + 1000).size(), 3u);
}

TEST(episode_store, reopen_closes_the_checkpointed_episode_cut_short) {
  test::temp_dir dir;
  const auto path = dir.file("a.db");
  {
    db::episode_store store(path);
    auto last = ep(state::walking, t0 + 10, t0 + 25, 20);
    last.faulty_sensors = 1 << 9;
    const std::vector<db::store_item> items{ep(state::standing, t0, t0 + 10),
                                            db::checkpoint{ep(state::walking, t0 + 10, t0 + 20, 10)},
                                            db::checkpoint{last}};
    store.write(items);
    // The process dies here: the walk never closes.
  }
  {
    db::episode_store store(path);
    ASSERT_TRUE(store.recovered());
    EXPECT_EQ(store.recovered()->st, state::walking);
    EXPECT_DOUBLE_EQ(store.recovered()->end_t_s, t0 + 25);
    const auto eps = store.episodes_between(t0, t0 + 100);
    ASSERT_EQ(eps.size(), 2u);
    EXPECT_TRUE(eps[1].cut_short);
    EXPECT_EQ(eps[1].steps, 20);
    EXPECT_EQ(eps[1].faulty_sensors, 1 << 9) << "the checkpoint keeps the data quality";
    EXPECT_FALSE(store.in_progress());
  }
  db::episode_store again(path);
  EXPECT_FALSE(again.recovered());
  EXPECT_EQ(again.episodes_between(t0, t0 + 100).size(), 2u);
  EXPECT_EQ(again.db().pragma("integrity_check"), "ok");
}

TEST(episode_store, closing_an_episode_clears_its_checkpoint_and_stale_ones_are_ignored) {
  test::temp_dir dir;
  db::episode_store store(dir.file("a.db"));
  const auto walk = ep(state::walking, t0, t0 + 20, 30);
  store.write(std::vector<db::store_item>{db::checkpoint{walk}, walk});
  EXPECT_FALSE(store.in_progress());
  store.write(std::vector<db::store_item>{db::checkpoint{walk}});  // late snapshot of a closed episode
  EXPECT_FALSE(store.in_progress());
  store.write(std::vector<db::store_item>{db::checkpoint{ep(state::standing, t0 + 20, t0 + 22)}});
  EXPECT_TRUE(store.in_progress());
}

TEST(episode_store, summaries_recompute_and_read_back) {
  test::temp_dir dir;
  db::episode_store store(dir.file("a.db"));
  const auto tz = db::load_time_zone("Europe/Berlin");
  const double a = tz.day_start_t_s({2026, 10, 24}) + 22 * 3600;  // 22:00 local on the 24th
  store.write(std::vector<db::store_item>{ep(state::walking, a, a + 4 * 3600, 20000)});
  const auto made = store.recompute_summaries(tz, {2026, 10, 24}, {2026, 10, 25});
  const auto read = store.summaries_between({2026, 10, 1}, {2026, 10, 31});
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[0].date, "2026-10-24");
  EXPECT_EQ(read[1].tz, "Europe/Berlin");
  EXPECT_DOUBLE_EQ(read[0].walking_s, 2 * 3600);
  EXPECT_DOUBLE_EQ(read[1].walking_s, 2 * 3600);
  EXPECT_DOUBLE_EQ(read[1].walking_min_by_hour[0], 60);
  EXPECT_EQ(read[0].steps + read[1].steps, 20000);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(read[i].walking_min_by_hour, made[i].walking_min_by_hour);
    EXPECT_EQ(read[i].walking_bouts, made[i].walking_bouts);
    EXPECT_EQ(read[i].valid, made[i].valid);
  }
}

TEST(store_reader, its_kept_summaries_query_answers_each_range_and_sees_new_rows) {
  test::temp_dir dir;
  db::episode_store store(dir.file("a.db"));
  const auto tz = db::load_time_zone("Europe/Berlin");
  db::store_reader reader(dir.file("a.db"));
  EXPECT_TRUE(reader.summaries({2026, 10, 1}, {2026, 10, 31}).empty());
  const double a = tz.day_start_t_s({2026, 10, 24}) + 22 * 3600;
  store.write(std::vector<db::store_item>{ep(state::walking, a, a + 4 * 3600, 20000)});
  store.recompute_summaries(tz, {2026, 10, 24}, {2026, 10, 25});
  // The same prepared statement, new bindings each time, the writer's new rows seen.
  EXPECT_EQ(reader.summaries({2026, 10, 1}, {2026, 10, 31}).size(), 2u);
  const auto one = reader.summaries({2026, 10, 25}, {2026, 10, 25});
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].date, "2026-10-25");
  EXPECT_TRUE(reader.summaries({2026, 11, 1}, {2026, 10, 1}).empty());
  EXPECT_EQ(reader.summaries({2026, 10, 24}, {2026, 10, 25}).size(), 2u);
}

namespace {

// A row of `n` samples at 100 Hz from first_t_s, every count 100 + the sample's index.
db::raw_minute raw_row(double first_t_s, int n = 6000) {
  db::raw_minute_encoder e;
  for (int i = 0; i < n; ++i) {
    core::adc_array a;
    a.fill(static_cast<std::uint16_t>(100 + i % 3000));
    e.push(first_t_s + i * 0.01, a);
  }
  return {static_cast<std::int64_t>(std::floor(first_t_s / 60)) * 60, first_t_s, n, e.finish()};
}

}  // namespace

TEST(episode_store, migrates_a_version_2_file_in_place_keeping_its_rows) {
  test::temp_dir dir;
  const auto path = dir.file("v2.db");
  make_old_file(path, 2, "INSERT INTO raw_minutes (minute_t_s, samples, data) VALUES (120, 3, x'0102')");
  db::episode_store store(path);
  EXPECT_EQ(store.db().user_version(), db::schema_version);
  const auto eps = store.episodes_between(0, 1000);
  ASSERT_EQ(eps.size(), 1u);
  EXPECT_EQ(eps[0].steps, 100);
  const auto old_rows = store.raw_minutes_between(0, 1000);
  ASSERT_EQ(old_rows.size(), 1u);
  EXPECT_EQ(old_rows[0].first_t_s, 120.0);
  EXPECT_EQ(old_rows[0].samples, 3);
  // Not format 1: reading its samples names the row instead of inventing samples.
  EXPECT_THROW(store.raw_samples_between(0, 1000), std::runtime_error);
  // Two rows of one minute (a restart inside it) no longer replace each other.
  store.write(std::vector<db::store_item>{raw_row(t0 + 0.5, 1000), raw_row(t0 + 30.5, 1000)});
  EXPECT_EQ(store.raw_minutes_between(1000, std::int64_t{1} << 40).size(), 2u);
  EXPECT_EQ(store.db().pragma("integrity_check"), "ok");
}

TEST(episode_store, raw_samples_read_back_decoded_by_time_range) {
  test::temp_dir dir;
  db::episode_store store(dir.file("a.db"));
  const double start = std::floor(t0 / 60) * 60 + 0.005;
  store.write(std::vector<db::store_item>{raw_row(start), raw_row(start + 60), raw_row(start + 120)});
  const auto all = store.raw_samples_between(0, 1e12);
  ASSERT_EQ(all.size(), 18000u);
  EXPECT_EQ(all[6000].adc[0], 100);
  EXPECT_EQ(all[5999].adc[9], 100 + 5999 % 3000);
  const auto some = store.raw_samples_between(start + 59.5, start + 60.5);  // across two rows
  ASSERT_EQ(some.size(), 100u);
  EXPECT_NEAR(some.front().t_s, start + 59.5, 1e-3);
  for (std::size_t i = 1; i < some.size(); ++i) EXPECT_GT(some[i].t_s, some[i - 1].t_s);
}

TEST(episode_store, raw_retention_deletes_old_minutes_a_bounded_number_per_pass) {
  test::temp_dir dir;
  db::store_options o;
  o.raw_retention_s = 3600;
  o.raw_prune_rows = 50;
  o.raw_prune_interval_s = 120;
  db::episode_store store(dir.file("a.db"), o);
  const double m0 = std::floor(t0 / 60) * 60;
  std::vector<db::store_item> backlog;
  for (int m = 0; m < 180; ++m) backlog.push_back(raw_row(m0 + m * 60, 10));
  store.write(backlog);  // 119 minutes are beyond the hour before the newest: 50 go at once
  auto kept = [&] { return store.raw_minutes_between(0, std::int64_t{1} << 40).size(); };
  EXPECT_EQ(kept(), 130u);
  store.write(std::vector<db::store_item>{ep(state::standing, m0 + 179 * 60 - 2, m0 + 179 * 60 - 1)});
  EXPECT_EQ(kept(), 80u);  // a full pass: the next write runs another
  store.write(std::vector<db::store_item>{ep(state::standing, m0 + 179 * 60 - 1, m0 + 179 * 60)});
  EXPECT_EQ(kept(), 61u);  // the newest minute and the hour before it
  const auto rows = store.raw_minutes_between(0, std::int64_t{1} << 40);
  EXPECT_EQ(rows.front().minute_t_s, static_cast<std::int64_t>(m0) + 119 * 60);
  // The backlog is gone: the next pass waits for raw_prune_interval_s of written time.
  store.write(std::vector<db::store_item>{raw_row(m0 + 180 * 60, 10)});
  EXPECT_EQ(kept(), 62u);
  store.write(std::vector<db::store_item>{raw_row(m0 + 181 * 60, 10)});
  EXPECT_EQ(kept(), 61u);
}

TEST(episode_store, read_only_viewer_reads_but_never_writes) {
  test::temp_dir dir;
  const auto path = dir.file("a.db");
  db::episode_store writer(path);
  writer.write(std::vector<db::store_item>{ep(state::standing, t0, t0 + 10)});
  db::store_options o;
  o.read_only = true;
  db::episode_store viewer(path, o);
  EXPECT_EQ(viewer.episodes_between(0, 1e10).size(), 1u);
  EXPECT_THROW(viewer.write(std::vector<db::store_item>{ep(state::standing, t0 + 10, t0 + 20)}), db::sqlite_error);
}

TEST(time_zone_file, loads_system_zones_and_names_what_is_wrong) {
  EXPECT_EQ(db::load_time_zone("Europe/Berlin").name(), "Europe/Berlin");
  EXPECT_EQ(db::load_time_zone("UTC").utc_offset_s(t0), 0);
  EXPECT_THROW(db::load_time_zone("Mars/Olympus_Mons"), std::runtime_error);
  EXPECT_THROW(db::load_time_zone("../etc/passwd"), std::runtime_error);
  try {
    db::load_time_zone("Nowhere/City");
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown zone 'Nowhere/City'"), std::string::npos);
  }
}

TEST(time_zone_file, offsets_agree_with_the_c_library_from_1970_to_2100) {
  std::mt19937_64 rng(1);
  for (const char* z : {"Europe/Berlin", "America/New_York", "Australia/Lord_Howe", "Africa/Casablanca",
                        "Pacific/Chatham", "America/Santiago", "Antarctica/Troll"}) {
    const auto tz = db::load_time_zone(z);
    ::setenv("TZ", z, 1);
    ::tzset();
    for (int i = 0; i < 3000; ++i) {
      const auto t = static_cast<std::time_t>(rng() % 4'102'444'800ULL);
      std::tm tm{};
      ::localtime_r(&t, &tm);
      ASSERT_EQ(tz.utc_offset_s(static_cast<double>(t)), tm.tm_gmtoff) << z << " at " << t;
    }
  }
  ::unsetenv("TZ");
  ::tzset();
}

TEST(episode_store, an_episode_over_stored_time_is_left_out_and_counted_not_stored_twice) {
  test::temp_dir dir;
  db::episode_store store(dir.file("e.db"));
  const std::vector<db::store_item> day = {ep(state::standing, t0, t0 + 60), ep(state::walking, t0 + 60, t0 + 120, 90),
                                           core::gap{t0 + 120, t0 + 130}, ep(state::standing, t0 + 130, t0 + 200)};
  EXPECT_EQ(store.write(day).refused_episodes, 0u);
  // The same day again, and an episode that only overlaps (a clock that went back 10 s).
  const auto again = store.write(day);
  EXPECT_EQ(again.refused_episodes, 3u);
  EXPECT_EQ(again.refused_gaps, 1u);
  ASSERT_TRUE(again.first_refused);
  EXPECT_EQ(again.first_refused->start_t_s, t0);
  const std::vector<db::store_item> back = {ep(state::off_feet, t0 + 190, t0 + 260),
                                            ep(state::walking, t0 + 260, t0 + 300)};
  EXPECT_EQ(store.write(back).refused_episodes, 1u);
  const auto eps = store.episodes_between(0, 1e12);
  ASSERT_EQ(eps.size(), 4u);  // the day's three, and the walk after it
  EXPECT_EQ(eps[2].st, state::standing);
  EXPECT_EQ(eps[3].start_t_s, t0 + 260);
  EXPECT_EQ(store.gaps_between(0, 1e12).size(), 1u);
  EXPECT_TRUE(store.covered(t0 + 10, t0 + 11));
  EXPECT_FALSE(store.covered(t0 + 200, t0 + 260));  // back to back with stored time is not over it
  // A checkpoint over stored time is not kept either (recovery would store it as an episode).
  store.write(std::vector<db::store_item>{db::checkpoint{ep(state::walking, t0 + 100, t0 + 110)}});
  EXPECT_FALSE(store.in_progress());
}
