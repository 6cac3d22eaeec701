#pragma once
// Whether the hub's copy of a wearer equals a home's SQLite record exactly: every episode (all
// fields), gap and daily summary (all fields), no duplicate, nothing missing. gtest expectations.

#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "db/episode_store.hpp"
#include "db/postgres/hub_records.hpp"
#include "db/postgres/pg_connection.hpp"

namespace insoled::test {

inline bool same_summary(const core::daily_summary& a, const core::daily_summary& b) {
  return a.date == b.date && a.tz == b.tz && a.coverage_s == b.coverage_s && a.valid == b.valid &&
         a.walking_s == b.walking_s && a.standing_s == b.standing_s && a.off_feet_s == b.off_feet_s &&
         a.walking_bouts == b.walking_bouts && a.bouts_lt10s == b.bouts_lt10s && a.bouts_10_30s == b.bouts_10_30s &&
         a.bouts_30_60s == b.bouts_30_60s && a.bouts_ge60s == b.bouts_ge60s && a.bout_median_s == b.bout_median_s &&
         a.bout_p90_s == b.bout_p90_s && a.bout_longest_s == b.bout_longest_s && a.steps == b.steps &&
         a.cadence_spm == b.cadence_spm && a.sit_to_stand == b.sit_to_stand &&
         a.walking_min_by_hour == b.walking_min_by_hour;
}

inline bool same_episode(const core::episode& a, const core::episode& b) {
  return a.st == b.st && a.start_t_s == b.start_t_s && a.end_t_s == b.end_t_s && a.steps == b.steps &&
         a.classifier == b.classifier && a.mean_confidence == b.mean_confidence && a.gap_s == b.gap_s &&
         a.cut_short == b.cut_short && a.faulty_sensors == b.faulty_sensors;
}

// Adds a failure per difference; returns the number of rows compared.
inline std::size_t expect_same_record(db::pg::connection& c, const std::string& wearer, const std::string& home_db) {
  db::store_options o;
  o.read_only = true;
  db::episode_store home(home_db, o);
  const auto episodes = home.episodes_between(0, 1e12);
  const auto gaps = home.gaps_between(0, 1e12);
  const auto days = home.summaries_between({1970, 1, 1}, {2200, 1, 1});
  db::pg::episode_range q;
  q.to_t_s = 1e12;
  q.limit = 100000000;
  auto at_hub = db::pg::get_episodes(c, wearer, q);
  std::reverse(at_hub.begin(), at_hub.end());
  EXPECT_EQ(at_hub.size(), episodes.size()) << wearer << " episodes";
  for (std::size_t i = 0; i < std::min(at_hub.size(), episodes.size()); ++i)
    EXPECT_TRUE(same_episode(at_hub[i], episodes[i])) << wearer << " episode " << i;
  const auto g = db::pg::get_gaps(c, wearer, 0, 1e12);
  EXPECT_EQ(g.size(), gaps.size()) << wearer << " gaps";
  for (std::size_t i = 0; i < std::min(g.size(), gaps.size()); ++i)
    EXPECT_TRUE(g[i].start_t_s == gaps[i].start_t_s && g[i].end_t_s == gaps[i].end_t_s) << wearer << " gap " << i;
  const auto s = db::pg::get_summaries(c, wearer, {1970, 1, 1}, {2200, 1, 1});
  EXPECT_EQ(s.size(), days.size()) << wearer << " summaries";
  for (std::size_t i = 0; i < std::min(s.size(), days.size()); ++i)
    EXPECT_TRUE(same_summary(s[i], days[i])) << wearer << " summary " << days[i].date;
  return episodes.size() + gaps.size() + days.size();
}

}  // namespace insoled::test
