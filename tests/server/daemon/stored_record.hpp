#pragma once
// What a daemon left in its SQLite file, read back after it stopped, and the comparison of two
// such records (the episodes to the sample, the days' minutes): for the tests that replay the same
// recording twice and expect the same record, whatever happened in between.

#include <gtest/gtest.h>

#include "core/daily/time_zone.hpp"
#include "db/episode_store.hpp"

namespace insoled::test {

struct stored_record {
  std::vector<core::episode> episodes;
  std::vector<core::daily_summary> days;
};

// Every episode, and the UTC days of `first_t_s` and the day after.
inline stored_record read_stored_record(const std::string& db_path, double first_t_s) {
  db::store_options o;
  o.read_only = true;
  db::episode_store store(db_path, o);
  const auto day = core::time_zone::utc().local_date(first_t_s);
  return {store.episodes_between(0, 1e12), store.summaries_between(day, core::next_day(day))};
}

inline void expect_same_record(const stored_record& a, const stored_record& b) {
  ASSERT_EQ(a.episodes.size(), b.episodes.size());
  for (std::size_t i = 0; i < a.episodes.size(); ++i) {
    EXPECT_EQ(a.episodes[i].st, b.episodes[i].st) << i;
    EXPECT_DOUBLE_EQ(a.episodes[i].start_t_s, b.episodes[i].start_t_s) << i;
    EXPECT_DOUBLE_EQ(a.episodes[i].end_t_s, b.episodes[i].end_t_s) << i;
    EXPECT_EQ(a.episodes[i].steps, b.episodes[i].steps) << i;
  }
  ASSERT_EQ(a.days.size(), b.days.size());
  for (std::size_t i = 0; i < a.days.size(); ++i) {
    EXPECT_DOUBLE_EQ(a.days[i].coverage_s, b.days[i].coverage_s);
    EXPECT_DOUBLE_EQ(a.days[i].walking_s, b.days[i].walking_s);
    EXPECT_DOUBLE_EQ(a.days[i].standing_s, b.days[i].standing_s);
    EXPECT_EQ(a.days[i].steps, b.days[i].steps);
  }
}

}  // namespace insoled::test
