#include "core/daily/wall_time.hpp"

#include <gtest/gtest.h>

using namespace insoled::core;

namespace {

// Europe/Berlin around 2026: CET (+1 h), CEST (+2 h) from 2026-03-29T01:00Z to 2026-10-25T01:00Z.
time_zone berlin_2026() {
  const std::int64_t spring = 1774746000;  // 2026-03-29T01:00:00Z
  const std::int64_t autumn = 1792890000;  // 2026-10-25T01:00:00Z
  return time_zone("Europe/Berlin", 3600, {{spring, 7200}, {autumn, 3600}});
}

double utc(const char* text, const time_zone& tz) {
  const auto w = parse_wall_time(text);
  EXPECT_TRUE(w.has_value()) << text;
  return w ? to_utc_s(*w, tz) : -1;
}

}  // namespace

TEST(wall_time, parses_dates_times_and_offsets) {
  const auto tz = time_zone::utc();
  EXPECT_EQ(utc("1970-01-02", tz), 86400);
  EXPECT_EQ(utc("1970-01-01T01:02", tz), 3720);
  EXPECT_EQ(utc("1970-01-01 01:02:03", tz), 3723);
  EXPECT_DOUBLE_EQ(utc("1970-01-01T00:00:01.25Z", tz), 1.25);
  EXPECT_EQ(utc("1970-01-01T02:00:00+02:00", berlin_2026()), 0);
  EXPECT_EQ(utc("1969-12-31T23:30:00-00:30", berlin_2026()), 0);
}

TEST(wall_time, refuses_what_is_not_iso_8601) {
  for (const char* bad :
       {"", "2026-13-01", "2026-02-30", "2026-01-01T24:00", "2026-01-01T10", "2026-01-01T10:00:60",
        "2026-01-01T10:00+2", "2026-01-01X", "yesterday", "2026-01-01T10:00:00.", "2026-01-01T10:00Zx"}) {
    EXPECT_FALSE(parse_wall_time(bad).has_value()) << bad;
  }
}

TEST(wall_time, local_time_uses_the_zone_offset_in_force) {
  const auto tz = berlin_2026();
  EXPECT_EQ(utc("2026-01-15T00:00", tz), 1768431600);  // 2026-01-14T23:00Z
  EXPECT_EQ(utc("2026-07-01T00:00", tz), 1782856800);  // 2026-06-30T22:00Z
}

TEST(wall_time, skipped_and_repeated_local_times) {
  const auto tz = berlin_2026();
  // 02:30 on 2026-03-29 does not exist in Berlin: read with the old offset (+1 h) = 01:30Z.
  EXPECT_EQ(utc("2026-03-29T02:30", tz), 1774747800);
  // 02:30 on 2026-10-25 happens twice: the first (CEST, +2 h) = 00:30Z.
  EXPECT_EQ(utc("2026-10-25T02:30", tz), 1792888200);
  EXPECT_EQ(utc("2026-10-25T03:30", tz), 1792895400);  // 02:30Z
}

TEST(wall_time, an_instant_needs_z_or_an_offset) {
  EXPECT_EQ(insoled::core::parse_instant("2026-12-16T09:00:00.5+01:00"), 1797408000.5);
  EXPECT_EQ(insoled::core::parse_instant("2026-12-16T08:00:00Z"), 1797408000.0);
  EXPECT_FALSE(insoled::core::parse_instant("2026-12-16T08:00:00"));
  EXPECT_FALSE(insoled::core::parse_instant("yesterday"));
}
