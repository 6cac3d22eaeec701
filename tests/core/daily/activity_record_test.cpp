#include "core/daily/activity_record.hpp"

#include <gtest/gtest.h>

#include "tests/core/daily/episode_stream.hpp"

using namespace insoled::core;
using insoled::test::episode_stream;

namespace {
const double midnight = static_cast<double>(days_from_civil({2026, 5, 2})) * 86400;
}

TEST(record_builder, summarizes_every_day_the_stream_touches) {
  episode_stream s(midnight - 60);
  s.run(state::standing, 30).run(state::walking, 60).run(state::standing, 30);
  const auto r = insoled::test::build(s.samples());
  ASSERT_EQ(r.episodes.size(), 3u);
  ASSERT_EQ(r.days.size(), 2u);
  EXPECT_EQ(r.days[0].date, "2026-05-01");
  EXPECT_EQ(r.days[1].date, "2026-05-02");
  EXPECT_DOUBLE_EQ(r.days[0].walking_s + r.days[1].walking_s, 60);
  EXPECT_NEAR(r.days[0].coverage_s, 60, 1e-6);
  EXPECT_NEAR(static_cast<double>(r.days[0].steps + r.days[1].steps), 120, 2);
}

TEST(record_builder, a_stream_ending_at_midnight_makes_no_empty_next_day) {
  episode_stream s(midnight - 120);
  s.run(state::walking, 120);
  const auto r = insoled::test::build(s.samples());
  ASSERT_EQ(r.days.size(), 1u);
  EXPECT_EQ(r.days[0].date, "2026-05-01");
}

TEST(record_builder, nothing_in_nothing_out) {
  record_builder b;
  const auto r = b.finish(time_zone::utc());
  EXPECT_TRUE(r.episodes.empty());
  EXPECT_TRUE(r.days.empty());
}
