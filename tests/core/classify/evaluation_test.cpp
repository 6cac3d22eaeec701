#include "core/classify/evaluation.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

using namespace insoled::core;

namespace {

// 100 standing, 200 walking, 100 standing samples at 100 Hz.
recording reference() {
  recording r;
  for (int i = 0; i < 400; ++i) {
    recorded_sample s;
    s.t_s = i / 100.0;
    s.reference = (i >= 100 && i < 300) ? state::walking : state::standing;
    r.samples.push_back(s);
  }
  return r;
}

std::vector<state> predicted(int start, int stop) {
  std::vector<state> p(400, state::standing);
  for (int i = start; i < stop; ++i) p[static_cast<std::size_t>(i)] = state::walking;
  return p;
}

}  // namespace

TEST(evaluation, accuracy_and_delays_of_a_late_start_and_an_early_stop) {
  evaluation e;
  e.add(reference(), predicted(103, 295));  // starts 30 ms late, stops 50 ms early
  const auto s = e.summary();
  EXPECT_DOUBLE_EQ(s.standing, 1.0);
  EXPECT_DOUBLE_EQ(s.walking, 192.0 / 200.0);
  EXPECT_DOUBLE_EQ(s.mean, 0.5 * (1.0 + 192.0 / 200.0));
  EXPECT_EQ(s.delay_start_ms.count, 1u);
  EXPECT_NEAR(s.delay_start_ms.mean_ms, 30.0, 1e-9);
  EXPECT_NEAR(s.delay_stop_ms.mean_ms, -50.0, 1e-9);
  EXPECT_EQ(s.missed(), 0u);
  EXPECT_EQ(s.samples, 400u);
  EXPECT_EQ(s.recordings, 1u);
  EXPECT_TRUE(std::isnan(s.off_feet));
}

TEST(evaluation, a_change_further_than_one_second_is_missed) {
  evaluation e;
  e.add(reference(), predicted(100, 400));  // never stops
  const auto s = e.summary();
  EXPECT_EQ(s.missed_start, 0u);
  EXPECT_EQ(s.missed_stop, 1u);
  evaluation late;
  late.add(reference(), predicted(201, 300));  // 1.01 s late
  EXPECT_EQ(late.summary().missed_start, 1u);
}

TEST(evaluation, nearest_predicted_change_counts_and_sd_is_over_recordings) {
  evaluation e;
  auto p = predicted(90, 300);  // 100 ms early
  p[95] = state::standing;      // flicker: changes at 90 and 96; 96 is nearer
  e.add(reference(), p);
  e.add(reference(), predicted(104, 300));
  const auto s = e.summary();
  EXPECT_EQ(s.delay_start_ms.count, 2u);
  EXPECT_NEAR(s.delay_start_ms.mean_ms, 0.0, 1e-9);  // -40 and +40
  EXPECT_NEAR(s.delay_start_ms.sd_ms, 40.0, 1e-9);
}

TEST(evaluation, unlabelled_samples_are_not_scored_and_off_feet_is_scored_apart) {
  auto r = reference();
  for (int i = 0; i < 50; ++i) r.samples[static_cast<std::size_t>(i)].reference.reset();
  for (int i = 300; i < 400; ++i) r.samples[static_cast<std::size_t>(i)].reference = state::off_feet;
  auto p = predicted(100, 300);
  for (int i = 0; i < 50; ++i) p[static_cast<std::size_t>(i)] = state::walking;  // wrong, but unlabelled
  for (int i = 300; i < 350; ++i) p[static_cast<std::size_t>(i)] = state::off_feet;
  evaluation e;
  e.add(r, p);
  const auto s = e.summary();
  EXPECT_EQ(s.standing_samples, 50u);
  EXPECT_DOUBLE_EQ(s.standing, 1.0);
  EXPECT_DOUBLE_EQ(s.off_feet, 0.5);
  EXPECT_EQ(s.off_feet_samples, 100u);
  EXPECT_EQ(s.samples, 400u);
  EXPECT_EQ(s.delay_stop_ms.count + s.missed_stop, 0u);  // walking -> off feet is no stop
}
