#include "core/daily/time_zone.hpp"

#include <fstream>
#include <iterator>
#include <vector>

#include <gtest/gtest.h>

#include "core/daily/tzif_parser.hpp"

using namespace insoled::core;

namespace {

std::optional<time_zone> system_zone(const std::string& name) {
  std::ifstream in("/usr/share/zoneinfo/" + name, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_tzif(name, std::as_bytes(std::span<const char>(bytes)));
}

double utc(int y, int m, int d, int hh = 0, int mm = 0) {
  return static_cast<double>(days_from_civil({y, m, d})) * 86400 + hh * 3600 + mm * 60;
}

double day_length_h(const time_zone& tz, civil_date d) {
  return (tz.day_start_t_s(next_day(d)) - tz.day_start_t_s(d)) / 3600;
}

}  // namespace

TEST(civil_date, round_trips_and_parses) {
  EXPECT_EQ(days_from_civil({1970, 1, 1}), 0);
  EXPECT_EQ(days_from_civil({2000, 3, 1}), 11017);
  for (long d = -1000; d < 100000; d += 37) EXPECT_EQ(days_from_civil(civil_from_days(d)), d);
  EXPECT_EQ(to_string({2026, 3, 9}), "2026-03-09");
  EXPECT_EQ(parse_civil_date("2024-02-29"), (civil_date{2024, 2, 29}));
  EXPECT_FALSE(parse_civil_date("2026-02-29"));
  EXPECT_FALSE(parse_civil_date("2026-2-28"));
}

TEST(tzif_parser, reads_berlin_with_both_dst_changes_of_2026) {
  const auto tz = system_zone("Europe/Berlin");
  ASSERT_TRUE(tz);
  EXPECT_EQ(tz->utc_offset_s(utc(2026, 1, 15)), 3600);
  EXPECT_EQ(tz->utc_offset_s(utc(2026, 7, 15)), 7200);
  EXPECT_EQ(tz->utc_offset_s(utc(2026, 3, 29, 0, 59)), 3600);
  EXPECT_EQ(tz->utc_offset_s(utc(2026, 3, 29, 1, 0)), 7200);
  EXPECT_EQ(tz->utc_offset_s(utc(2026, 10, 25, 0, 59)), 7200);
  EXPECT_EQ(tz->utc_offset_s(utc(2026, 10, 25, 1, 0)), 3600);
  EXPECT_DOUBLE_EQ(day_length_h(*tz, {2026, 3, 29}), 23);
  EXPECT_DOUBLE_EQ(day_length_h(*tz, {2026, 10, 25}), 25);
  EXPECT_DOUBLE_EQ(day_length_h(*tz, {2026, 6, 1}), 24);
  EXPECT_DOUBLE_EQ(tz->day_start_t_s({2026, 3, 29}), utc(2026, 3, 28, 23));
  EXPECT_EQ(tz->local_date(utc(2026, 3, 28, 23, 30)), (civil_date{2026, 3, 29}));
}

TEST(tzif_parser, footer_rule_extends_beyond_the_explicit_table) {
  const auto tz = system_zone("Europe/Berlin");
  ASSERT_TRUE(tz);
  // Last Sunday of March 2050 is the 27th, of October the 30th.
  EXPECT_EQ(tz->utc_offset_s(utc(2050, 3, 27, 0, 59)), 3600);
  EXPECT_EQ(tz->utc_offset_s(utc(2050, 3, 27, 1, 0)), 7200);
  EXPECT_EQ(tz->utc_offset_s(utc(2050, 10, 30, 1, 0)), 3600);
  EXPECT_DOUBLE_EQ(day_length_h(*tz, {2050, 3, 27}), 23);
}

TEST(tzif_parser, utc_and_refusals) {
  const auto u = system_zone("UTC");
  ASSERT_TRUE(u);
  EXPECT_EQ(u->utc_offset_s(utc(2026, 7, 1)), 0);
  const std::vector<std::byte> junk(100, std::byte{0x41});
  EXPECT_FALSE(parse_tzif("x", junk));
  EXPECT_FALSE(parse_tzif("x", {}));
}

TEST(posix_tz, southern_hemisphere_and_julian_days) {
  const auto syd = expand_posix_tz("AEST-10AEDT,M10.1.0,M4.1.0/3", 2026, 2026);
  ASSERT_TRUE(syd);
  EXPECT_EQ(syd->std_offset_s, 36000);
  ASSERT_EQ(syd->transitions.size(), 2u);
  // 2026-04-05 03:00 AEDT = 2026-04-04 16:00 UTC; 2026-10-04 02:00 AEST = 2026-10-03 16:00 UTC.
  EXPECT_EQ(syd->transitions[0].utc_t_s, static_cast<std::int64_t>(utc(2026, 4, 4, 16)));
  EXPECT_EQ(syd->transitions[0].offset_s, 36000);
  EXPECT_EQ(syd->transitions[1].utc_t_s, static_cast<std::int64_t>(utc(2026, 10, 3, 16)));
  EXPECT_EQ(syd->transitions[1].offset_s, 39600);
  const auto j = expand_posix_tz("XST5XDT,J60,J300", 2024, 2024);
  ASSERT_TRUE(j);
  EXPECT_EQ(j->transitions[0].utc_t_s, static_cast<std::int64_t>(utc(2024, 3, 1, 7)));  // leap year: J60 = Mar 1
  EXPECT_FALSE(expand_posix_tz("CET-1CEST,M13.5.0,M10.5.0", 2026, 2026));
  EXPECT_FALSE(expand_posix_tz("", 2026, 2026));
}

TEST(time_zone, day_starts_after_a_skipped_midnight) {
  // Local midnight skipped: at 2026-09-06 05:00 UTC, -05:00 becomes -04:00 (00:00 -> 01:00).
  const time_zone tz("Test/Skip", -18000, {{static_cast<std::int64_t>(utc(2026, 9, 6, 5)), -14400}});
  EXPECT_DOUBLE_EQ(tz.day_start_t_s({2026, 9, 6}), utc(2026, 9, 6, 5));
  EXPECT_DOUBLE_EQ(day_length_h(tz, {2026, 9, 6}), 23);
  EXPECT_DOUBLE_EQ(day_length_h(tz, {2026, 9, 5}), 24);
}
