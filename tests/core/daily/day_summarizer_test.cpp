#include "core/daily/day_summarizer.hpp"

#include <fstream>
#include <iterator>
#include <numeric>

#include <gtest/gtest.h>

#include "core/daily/tzif_parser.hpp"

using namespace insoled::core;

namespace {

double utc(int y, int m, int d, int hh = 0, int mm = 0) {
  return static_cast<double>(days_from_civil({y, m, d})) * 86400 + hh * 3600 + mm * 60;
}

episode ep(state st, double a, double b, long steps = 0, double gap_s = 0) {
  episode e;
  e.st = st;
  e.start_t_s = a;
  e.end_t_s = b;
  e.steps = steps;
  e.gap_s = gap_s;
  return e;
}

time_zone berlin() {
  std::ifstream in("/usr/share/zoneinfo/Europe/Berlin", std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return *parse_tzif("Europe/Berlin", std::as_bytes(std::span<const char>(bytes)));
}

double sum(const std::array<double, 24>& h) { return std::accumulate(h.begin(), h.end(), 0.0); }

// The summary of local day d when the wearer walks from its first instant to its last.
daily_summary walking_all_day(const time_zone& tz, civil_date d) {
  const std::vector<episode> eps{ep(state::walking, tz.day_start_t_s(d), tz.day_start_t_s(next_day(d)))};
  return summarize_day(tz, d, eps, {});
}

}  // namespace

TEST(day_summarizer, episode_crossing_midnight_is_split) {
  const auto tz = time_zone::utc();
  const std::vector<episode> eps{ep(state::walking, utc(2026, 5, 1, 23, 50), utc(2026, 5, 2, 0, 10), 240)};
  const auto days = summarize_days(tz, {2026, 5, 1}, {2026, 5, 2}, eps, {});
  ASSERT_EQ(days.size(), 2u);
  EXPECT_EQ(days[0].date, "2026-05-01");
  EXPECT_EQ(days[0].tz, "UTC");
  EXPECT_DOUBLE_EQ(days[0].walking_s, 600);
  EXPECT_DOUBLE_EQ(days[1].walking_s, 600);
  EXPECT_EQ(days[0].steps, 120);
  EXPECT_EQ(days[1].steps, 120);
  EXPECT_DOUBLE_EQ(days[0].cadence_spm, 12);
  EXPECT_EQ(days[0].walking_bouts, 1);  // counted whole, on the day it starts
  EXPECT_EQ(days[1].walking_bouts, 0);
  EXPECT_DOUBLE_EQ(days[0].bout_longest_s, 1200);
  EXPECT_DOUBLE_EQ(days[0].walking_min_by_hour[23], 10);
  EXPECT_DOUBLE_EQ(days[1].walking_min_by_hour[0], 10);
}

TEST(day_summarizer, berlin_23_hour_day_has_no_hour_2) {
  const auto s = walking_all_day(berlin(), {2026, 3, 29});
  EXPECT_DOUBLE_EQ(s.coverage_s, 23 * 3600);
  EXPECT_DOUBLE_EQ(s.walking_s, 23 * 3600);
  EXPECT_DOUBLE_EQ(s.walking_min_by_hour[2], 0);
  EXPECT_DOUBLE_EQ(s.walking_min_by_hour[1], 60);
  EXPECT_DOUBLE_EQ(s.walking_min_by_hour[3], 60);
  EXPECT_NEAR(sum(s.walking_min_by_hour), 23 * 60, 1e-9);
  EXPECT_TRUE(s.valid);
}

TEST(day_summarizer, berlin_25_hour_day_sums_the_repeated_hour) {
  const auto s = walking_all_day(berlin(), {2026, 10, 25});
  EXPECT_DOUBLE_EQ(s.coverage_s, 25 * 3600);
  EXPECT_DOUBLE_EQ(s.walking_min_by_hour[2], 120);
  EXPECT_DOUBLE_EQ(s.walking_min_by_hour[1], 60);
  EXPECT_NEAR(sum(s.walking_min_by_hour), 25 * 60, 1e-9);
}

TEST(day_summarizer, bout_bins_percentiles_and_sit_to_stand) {
  const auto tz = time_zone::utc();
  const double t = utc(2026, 5, 1, 8);
  std::vector<episode> eps;
  double now = t;
  auto add = [&](state st, double d) {
    eps.push_back(ep(st, now, now + d));
    now += d;
  };
  add(state::off_feet, 600);
  add(state::standing, 20);  // sit to stand
  add(state::walking, 5);
  add(state::standing, 20);
  add(state::walking, 15);
  add(state::off_feet, 100);
  add(state::walking, 45);  // sit to stand (straight into walking)
  add(state::standing, 10);
  add(state::walking, 120);
  const auto s = summarize_day(tz, {2026, 5, 1}, eps, {});
  EXPECT_EQ(s.walking_bouts, 4);
  EXPECT_EQ(s.bouts_lt10s, 1);
  EXPECT_EQ(s.bouts_10_30s, 1);
  EXPECT_EQ(s.bouts_30_60s, 1);
  EXPECT_EQ(s.bouts_ge60s, 1);
  EXPECT_DOUBLE_EQ(s.bout_median_s, 30);          // (15 + 45) / 2
  EXPECT_DOUBLE_EQ(s.bout_p90_s, 45 + 0.7 * 75);  // rank 2.7 of 5, 15, 45, 120
  EXPECT_DOUBLE_EQ(s.bout_longest_s, 120);
  EXPECT_EQ(s.sit_to_stand, 2);
  EXPECT_DOUBLE_EQ(s.walking_s, 185);
  EXPECT_DOUBLE_EQ(s.standing_s, 50);
  EXPECT_DOUBLE_EQ(s.off_feet_s, 700);
  EXPECT_DOUBLE_EQ(s.coverage_s, 935);
  EXPECT_FALSE(s.valid);
}

TEST(day_summarizer, holes_inside_episodes_are_not_coverage) {
  const auto tz = time_zone::utc();
  const double t = utc(2026, 5, 1, 23, 59);
  // A walk over midnight with a 30 s hole on each side of it.
  const std::vector<episode> eps{ep(state::walking, t, t + 120, 0, 60)};
  const std::vector<gap> gaps{{t + 20, t + 50}, {t + 70, t + 100}, {t + 500, t + 600}};
  const auto days = summarize_days(tz, {2026, 5, 1}, {2026, 5, 2}, eps, gaps);
  EXPECT_DOUBLE_EQ(days[0].coverage_s, 30);
  EXPECT_DOUBLE_EQ(days[1].coverage_s, 30);
  EXPECT_DOUBLE_EQ(days[0].walking_min_by_hour[23], 0.5);
  EXPECT_DOUBLE_EQ(days[1].walking_min_by_hour[0], 0.5);
}

TEST(day_summarizer, valid_needs_the_configured_coverage) {
  const auto tz = time_zone::utc();
  const std::vector<episode> eps{ep(state::standing, utc(2026, 5, 1, 6), utc(2026, 5, 1, 14))};
  EXPECT_FALSE(summarize_day(tz, {2026, 5, 1}, eps, {}).valid);
  EXPECT_TRUE(summarize_day(tz, {2026, 5, 1}, eps, {}, summary_rules{8}).valid);
  const auto empty = summarize_day(tz, {2026, 5, 3}, eps, {});
  EXPECT_EQ(empty.coverage_s, 0);
  EXPECT_EQ(empty.cadence_spm, 0);
}
