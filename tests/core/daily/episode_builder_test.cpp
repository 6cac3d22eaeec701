#include "core/daily/episode_builder.hpp"

#include <string>

#include <gtest/gtest.h>

#include "core/base/text_buffer.hpp"
#include "tests/core/daily/episode_stream.hpp"

using namespace insoled::core;
using insoled::test::build;
using insoled::test::episode_stream;

namespace {
constexpr double tol_s = 1e-6;

void expect_one_episode(const episode_stream& s, state st, double duration_s) {
  const auto b = build(s.samples());
  ASSERT_EQ(b.episodes.size(), 1u);
  EXPECT_EQ(b.episodes[0].st, st);
  EXPECT_NEAR(b.episodes[0].duration_s(), duration_s, tol_s);
}
}  // namespace

TEST(episode_builder, one_run_is_one_episode_cut_short_at_the_end) {
  episode_stream s;
  const double t0 = s.now_t_s();
  s.run(state::standing, 30);
  const auto b = build(s.samples());
  ASSERT_EQ(b.episodes.size(), 1u);
  const auto& e = b.episodes[0];
  EXPECT_EQ(e.st, state::standing);
  EXPECT_NEAR(e.start_t_s, t0, tol_s);
  EXPECT_NEAR(e.duration_s(), 30.0, 1e-6);
  EXPECT_TRUE(e.cut_short);
  EXPECT_EQ(e.classifier, "test");
  EXPECT_NEAR(e.mean_confidence, 0.9, 1e-12);
  EXPECT_EQ(e.gap_s, 0);
  EXPECT_TRUE(b.gaps.empty());
}

TEST(episode_builder, flicker_shorter_than_min_duration_is_absorbed) {
  episode_stream s;
  s.run(state::standing, 10).run(state::walking, 1).run(state::standing, 10);
  expect_one_episode(s, state::standing, 21.0);
}

TEST(episode_builder, pause_shorter_than_merge_gap_does_not_split_a_walk) {
  episode_stream s;
  s.run(state::walking, 20).run(state::standing, 2.5).run(state::walking, 20);
  expect_one_episode(s, state::walking, 42.5);
}

TEST(episode_builder, pause_longer_than_merge_gap_splits_and_episodes_tile) {
  episode_stream s;
  const double t0 = s.now_t_s();
  s.run(state::walking, 20).run(state::standing, 5).run(state::walking, 20);
  const auto b = build(s.samples());
  ASSERT_EQ(b.episodes.size(), 3u);
  EXPECT_EQ(b.episodes[0].st, state::walking);
  EXPECT_EQ(b.episodes[1].st, state::standing);
  EXPECT_EQ(b.episodes[2].st, state::walking);
  EXPECT_NEAR(b.episodes[0].end_t_s, t0 + 20, tol_s);
  EXPECT_FALSE(b.episodes[0].cut_short);
  EXPECT_NEAR(b.episodes[1].start_t_s, b.episodes[0].end_t_s, tol_s);
  EXPECT_NEAR(b.episodes[1].duration_s(), 5, tol_s);
  EXPECT_NEAR(b.episodes[2].start_t_s, b.episodes[1].end_t_s, tol_s);
  EXPECT_TRUE(b.episodes[2].cut_short);
}

TEST(episode_builder, min_duration_per_state) {
  episode_rules r;
  r.min_duration_s = {4, 3, 10};  // off feet needs 10 s
  episode_stream s;
  s.run(state::standing, 20).run(state::off_feet, 8).run(state::standing, 20);
  EXPECT_EQ(build(s.samples(), r).episodes.size(), 1u);
  episode_stream s2;
  s2.run(state::standing, 20).run(state::off_feet, 12).run(state::standing, 20);
  EXPECT_EQ(build(s2.samples(), r).episodes.size(), 3u);
}

TEST(episode_builder, steps_are_heel_strikes_after_a_swing) {
  episode_stream s;
  s.run(state::standing, 10).run(state::walking, 60).run(state::standing, 10);
  const auto b = build(s.samples());
  ASSERT_EQ(b.episodes.size(), 3u);
  const auto& walk = b.episodes[1];
  EXPECT_NEAR(static_cast<double>(walk.steps), 120, 1);  // two feet, one strike each per second
  EXPECT_NEAR(walk.cadence_spm(), 120, 2);
  EXPECT_EQ(b.episodes[0].steps, 0);
  EXPECT_EQ(b.episodes[2].steps, 0);
}

TEST(episode_builder, dip_shorter_than_min_swing_is_not_a_step) {
  episode_stream s;
  s.run(state::walking, 30, 0.05);  // 50 ms below GRF_TH: chatter, not a swing
  EXPECT_EQ(build(s.samples()).episodes.at(0).steps, 0);
  episode_stream s2;
  s2.run(state::walking, 30, 0.15);
  EXPECT_NEAR(static_cast<double>(build(s2.samples()).episodes.at(0).steps), 60, 1);
}

TEST(episode_builder, min_walking_steps_holds_back_a_walk_without_steps) {
  episode_rules r;
  r.min_walking_steps = 8;
  episode_stream s;
  s.run(state::standing, 10).run(state::walking, 6, 0.0).run(state::standing, 10);  // no strikes
  const auto b = build(s.samples(), r);
  ASSERT_EQ(b.episodes.size(), 1u);
  EXPECT_EQ(b.episodes[0].st, state::standing);
}

TEST(episode_builder, short_hole_stays_inside_the_episode_as_a_gap) {
  episode_stream s;
  s.run(state::walking, 10).hole(1.0).run(state::walking, 10);
  const auto b = build(s.samples());
  ASSERT_EQ(b.episodes.size(), 1u);
  ASSERT_EQ(b.gaps.size(), 1u);
  EXPECT_NEAR(b.gaps[0].duration_s(), 1.0, 1e-6);
  EXPECT_NEAR(b.episodes[0].gap_s, 1.0, 1e-6);
  EXPECT_NEAR(b.episodes[0].duration_s(), 21.0, 1e-6);
  EXPECT_NEAR(b.episodes[0].covered_s(), 20.0, 1e-6);
  EXPECT_GE(b.gaps[0].start_t_s, b.episodes[0].start_t_s);
  EXPECT_LE(b.gaps[0].end_t_s, b.episodes[0].end_t_s);
}

TEST(episode_builder, long_hole_closes_the_episode_cut_short) {
  episode_stream s;
  s.run(state::standing, 10).hole(60).run(state::standing, 10);
  const auto b = build(s.samples());
  ASSERT_EQ(b.episodes.size(), 2u);
  ASSERT_EQ(b.gaps.size(), 1u);
  EXPECT_TRUE(b.episodes[0].cut_short);
  EXPECT_NEAR(b.episodes[0].duration_s(), 10.0, 1e-6);
  EXPECT_NEAR(b.gaps[0].start_t_s, b.episodes[0].end_t_s, tol_s);
  EXPECT_NEAR(b.gaps[0].end_t_s, b.episodes[1].start_t_s, tol_s);
  EXPECT_NEAR(b.gaps[0].duration_s(), 60.0, 1e-6);
}

TEST(episode_builder, in_progress_shows_the_open_episode) {
  episode_builder b;
  EXPECT_FALSE(b.in_progress());
  episode_stream s;
  const double t0 = s.now_t_s();
  s.run(state::walking, 12).run(state::standing, 1);
  for (const auto& x : s.samples()) b.push(x);
  const auto open = b.in_progress();
  ASSERT_TRUE(open);
  EXPECT_EQ(open->st, state::walking);
  EXPECT_NEAR(open->start_t_s, t0, tol_s);
  EXPECT_NEAR(open->duration_s(), 13, 1e-6);  // the unconfirmed second of standing included
  EXPECT_TRUE(open->cut_short);
  b.finish();
  EXPECT_FALSE(b.in_progress());
}

TEST(episode_builder, sample_not_later_than_the_previous_is_dropped) {
  episode_builder b;
  classified_sample s;
  s.t_s = 100;
  b.push(s);
  s.t_s = 99;
  b.push(s);
  s.t_s = 100;
  b.push(s);
  EXPECT_EQ(b.dropped_samples(), 2u);
}

namespace {
// At most `places` decimals in the shortest form that reads back: what every writer then prints.
::testing::AssertionResult has_at_most_places(double v, int places) {
  const std::string text = shortest_decimal(v);
  const auto dot = text.find('.');
  const auto decimals = dot == std::string::npos ? 0 : static_cast<int>(text.size() - dot - 1);
  if (text.find('e') == std::string::npos && decimals <= places) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << text << " has more than " << places << " decimals";
}
}  // namespace

TEST(episode_builder, writes_times_at_one_millisecond_and_cadence_at_two_places) {
  // Sample times as a recording's float32 offsets from a start with milliseconds produce them:
  // 1796886000.123 + 292.58f is not 1796886292.703 but ...292.7029998.
  episode_stream pattern(0);
  pattern.run(state::standing, 7.37)
      .run(state::walking, 13.13)
      .hole(1.5)
      .run(state::walking, 4)
      .run(state::standing, 9);
  std::vector<classified_sample> samples = pattern.samples();
  for (auto& s : samples) s.t_s = 1796886000.123 + static_cast<double>(static_cast<float>(s.t_s));
  const auto b = build(samples);
  ASSERT_GE(b.episodes.size(), 3u);
  for (const auto& e : b.episodes) {
    EXPECT_TRUE(has_at_most_places(e.start_t_s, 3));
    EXPECT_TRUE(has_at_most_places(e.end_t_s, 3));
    EXPECT_TRUE(has_at_most_places(e.gap_s, 3));
    EXPECT_TRUE(has_at_most_places(e.duration_s(), 3));
    EXPECT_TRUE(has_at_most_places(e.covered_s(), 3));
    EXPECT_TRUE(has_at_most_places(e.cadence_spm(), 2));
    EXPECT_TRUE(has_at_most_places(e.mean_confidence, 4));
  }
  for (const auto& g : b.gaps) {
    EXPECT_TRUE(has_at_most_places(g.start_t_s, 3));
    EXPECT_TRUE(has_at_most_places(g.duration_s(), 3));
  }
  for (const auto& d : b.days) {
    for (const double v :
         {d.coverage_s, d.walking_s, d.standing_s, d.off_feet_s, d.bout_median_s, d.bout_p90_s, d.bout_longest_s})
      EXPECT_TRUE(has_at_most_places(v, 3));
    EXPECT_TRUE(has_at_most_places(d.cadence_spm, 2));
    for (const double m : d.walking_min_by_hour) EXPECT_TRUE(has_at_most_places(m, 4));
    EXPECT_EQ(d.coverage_s, round_to_ms(d.walking_s + d.standing_s + d.off_feet_s));
  }
}

TEST(episode_builder, an_episode_carries_every_sensor_fault_declared_during_it) {
  episode_stream s;
  s.run(state::standing, 30).run(state::off_feet, 30).run(state::standing, 30);
  auto samples = s.samples();
  // l_heel faulty from the middle of the first standing to the middle of the off-feet spell,
  // r_met1 for one sample of the off-feet spell.
  for (std::size_t i = 1500; i < 4500; ++i) samples[i].faulty_sensors = 1 << 4;
  samples[4000].faulty_sensors |= 1 << 6;
  const auto b = build(samples);
  ASSERT_EQ(b.episodes.size(), 3u);
  EXPECT_EQ(b.episodes[0].faulty_sensors, 1 << 4);
  EXPECT_EQ(b.episodes[1].faulty_sensors, (1 << 4) | (1 << 6));
  EXPECT_EQ(b.episodes[2].faulty_sensors, 0) << "sound again";
}
