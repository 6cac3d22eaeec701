#include <gtest/gtest.h>

#include "core/classify/off_feet.hpp"

using namespace insoled::core;

namespace {

off_feet_params params(std::size_t window_n) {
  off_feet_params p;
  p.standing_load_n = 70;
  p.fraction = 0.5;  // threshold 35 N
  p.window_n = window_n;
  return p;
}

off_feet_params learning(std::size_t learn_blocks) {
  off_feet_params p = params(100);
  p.learn_blocks = learn_blocks;
  return p;
}

// One sample of `load_n` shared equally by the feet (standing or sitting: no steps).
bool push(off_feet_detector& d, double load_n, bool method_walking) {
  return d.push(load_n / 2, load_n / 2, method_walking);
}

// Pushes `seconds` x 100 samples of `load_n`; true iff the last one was off feet.
bool hold(off_feet_detector& d, double load_n, int seconds, bool method_walking = false) {
  bool off = false;
  for (int k = 0; k < 100 * seconds; ++k) off = push(d, load_n, method_walking);
  return off;
}

}  // namespace

TEST(off_feet_detector, decides_on_the_mean_load_over_its_window) {
  off_feet_detector d(params(4));
  EXPECT_TRUE(push(d, 10, false));   // mean 10
  EXPECT_TRUE(push(d, 50, false));   // mean 30
  EXPECT_FALSE(push(d, 60, false));  // mean 40
  EXPECT_TRUE(push(d, 5, false));    // mean 31.25
  EXPECT_FALSE(push(d, 70, false));  // window 50, 60, 5, 70: mean 46.25
  EXPECT_TRUE(push(d, 0, false));    // 60, 5, 70, 0: mean 33.75
}

TEST(off_feet_detector, a_walking_dip_is_not_off_feet_but_a_sustained_low_load_is) {
  off_feet_detector d(params(100));
  for (int k = 0; k < 300; ++k) {
    // Walking: one foot at a time, about 0.75 of the standing load on average, dipping to 20 N.
    const double load = k % 50 >= 40 ? 20.0 : 58.0;
    EXPECT_FALSE(push(d, load, false)) << k;
  }
  bool off = false;
  for (int k = 0; k < 100; ++k) off = push(d, 15.0, false);  // sitting, feet resting
  EXPECT_TRUE(off);
}

TEST(off_feet_detector, reset_restarts_the_window_and_zero_standing_load_disables_it) {
  off_feet_detector d(params(100));
  for (int k = 0; k < 100; ++k) push(d, 0, false);
  d.reset();
  EXPECT_FALSE(push(d, 60, false));
  off_feet_params none = params(10);
  none.standing_load_n = 0;
  off_feet_detector never(none);
  EXPECT_FALSE(push(never, 0, false));
}

TEST(off_feet_detector, learns_a_light_wearers_load_from_standing) {
  // Quiet standing at 46 N (the cohort stands at 70), then walking at 0.75 of it: 34.5 N on
  // average, below the cohort's 35 N threshold.
  off_feet_detector cohort(params(100));
  off_feet_detector wearer(learning(600));
  EXPECT_FALSE(hold(cohort, 46, 3));
  EXPECT_FALSE(hold(wearer, 46, 3));
  EXPECT_DOUBLE_EQ(wearer.reference_load_n(), 46);
  EXPECT_TRUE(hold(cohort, 34.5, 5));
  EXPECT_FALSE(hold(wearer, 34.5, 5));
  EXPECT_TRUE(hold(wearer, 15, 2));  // sitting: below 0.5 x 46 N
}

TEST(off_feet_detector, learns_from_walking_below_the_cohorts_threshold) {
  // A walk from the first sample at 30 N on average: off feet by the cohort's load until two
  // blocks the method calls walking have taught it the wearer's, clamped at 0.5 x 70 N.
  off_feet_detector d(learning(600));
  EXPECT_TRUE(hold(d, 30, 1, true));
  EXPECT_FALSE(hold(d, 30, 2, true));
  EXPECT_DOUBLE_EQ(d.reference_load_n(), 35);
  // The same load that the method does not call walking teaches nothing.
  off_feet_detector still(learning(600));
  EXPECT_TRUE(hold(still, 30, 5, false));
  EXPECT_DOUBLE_EQ(still.reference_load_n(), 70);
}

TEST(off_feet_detector, a_heavy_wearers_sitting_is_off_feet_once_learnt) {
  off_feet_detector cohort(params(100));
  off_feet_detector wearer(learning(600));
  hold(cohort, 120, 5);
  hold(wearer, 120, 5);
  EXPECT_FALSE(hold(cohort, 45, 3));  // feet resting under a chair: above 0.5 x 70 N
  EXPECT_TRUE(hold(wearer, 45, 3));   // ... but below 0.5 x 120 N
  // The reference is clamped to 2 x the cohort's load.
  hold(wearer, 400, 20);
  EXPECT_DOUBLE_EQ(wearer.reference_load_n(), 140);
}

TEST(off_feet_detector, long_sitting_does_not_teach_and_a_reset_keeps_what_was_learnt) {
  off_feet_detector d(learning(60));
  hold(d, 80, 10);
  EXPECT_TRUE(hold(d, 20, 600));  // ten minutes off feet: those blocks are not learnt
  EXPECT_DOUBLE_EQ(d.reference_load_n(), 80);
  d.reset();
  EXPECT_TRUE(hold(d, 38, 1));  // 38 < 0.5 x 80: the wearer's load, not the cohort's
  // The last 60 on-feet blocks decide: after a minute at 60 N the old 80 N are forgotten.
  hold(d, 60, 61);
  EXPECT_DOUBLE_EQ(d.reference_load_n(), 60);
}

namespace {

off_feet_params stepping(std::size_t hold_n) {
  off_feet_params p = learning(600);
  p.stepping_hold_n = hold_n;
  return p;
}

// A walk on an insole that reads low: steps of 0.55 s, the stance foot carrying `stance_n`, the
// swing foot nothing, double support both (0.1 s). Returns how many samples were off feet.
int walk(off_feet_detector& d, double stance_n, int steps) {
  int off = 0;
  for (int s = 0; s < steps; ++s) {
    for (int k = 0; k < 55; ++k) {
      const bool double_support = k < 10;
      const double left = (s % 2 == 0 || double_support) ? stance_n : 0;
      const double right = (s % 2 == 1 || double_support) ? stance_n : 0;
      off += d.push(left, right, false);
    }
  }
  return off;
}

}  // namespace

TEST(off_feet_detector, a_walk_that_reads_low_is_never_off_feet_while_it_steps) {
  // 70 N standing; the walk's stance foot reads 22 N (a 1 s mean of about 15 N: 21 % of
  // standing, far below the 35 N threshold). The mean-load rule alone calls most of it off feet.
  off_feet_detector mean_only(learning(600));
  off_feet_detector steps(stepping(200));
  hold(mean_only, 70, 3);
  hold(steps, 70, 3);
  EXPECT_GT(walk(mean_only, 22, 20), 500);
  EXPECT_EQ(walk(steps, 22, 20), 0);
  // Sitting down after it: off feet once 2 s have passed without a step (the last one, a
  // foot-off, was 45 samples before the walk ended) and the load is light.
  int first_off = -1;
  for (int k = 0; k < 400 && first_off < 0; ++k)
    if (push(steps, 6, false)) first_off = k;
  EXPECT_EQ(first_off, 200 - 45);
}

TEST(off_feet_detector, sitting_down_from_standing_is_quick_and_leg_crossing_is_not_a_step) {
  off_feet_detector d(stepping(200));
  hold(d, 70, 5);
  int first_off = -1;
  for (int k = 0; k < 300 && first_off < 0; ++k)
    if (push(d, 8, false)) first_off = k;
  EXPECT_GE(first_off, 0);
  EXPECT_LE(first_off, 60);  // the 1 s mean falls below 35 N after 0.56 s
  // Legs crossed and uncrossed, a foot lifted and put down hard: no step while the other foot
  // does not carry the wearer.
  for (int k = 0; k < 100; ++k) EXPECT_TRUE(d.push(0, 4, false));
  for (int k = 0; k < 100; ++k) EXPECT_TRUE(d.push(4, 4, false));
  for (int k = 0; k < 20; ++k) EXPECT_TRUE(d.push(0, 4, false));
  EXPECT_TRUE(d.push(15, 4, false));
  // Both feet loading (standing up): steps, so not off feet even before the mean has risen.
  for (int k = 0; k < 20; ++k) EXPECT_TRUE(d.push(2, 2, false));
  EXPECT_FALSE(d.push(20, 20, false));
}

TEST(off_feet_detector, a_stream_starting_light_waits_for_the_hold_and_a_gap_while_seated_keeps_it) {
  off_feet_detector d(stepping(150));
  for (int k = 0; k < 149; ++k) EXPECT_FALSE(push(d, 5, false)) << k;
  EXPECT_TRUE(push(d, 5, false));
  d.reset();  // a link gap while seated: still off feet
  EXPECT_TRUE(push(d, 5, false));
  hold(d, 70, 2);
  d.reset();  // a gap while on the feet: the hold starts again
  EXPECT_FALSE(push(d, 5, false));
}

TEST(off_feet_detector, what_was_learnt_is_restored) {
  off_feet_detector d(learning(60));
  hold(d, 50, 10);
  hold(d, 90, 70);
  const auto l = d.learnt();
  ASSERT_EQ(l.block_means_n.size(), 60u);
  off_feet_detector e(learning(60));
  e.restore(l);
  EXPECT_DOUBLE_EQ(e.reference_load_n(), d.reference_load_n());
  EXPECT_EQ(e.learnt().block_means_n, l.block_means_n);
  // A shorter ring keeps the newest.
  off_feet_detector f(learning(10));
  f.restore(l);
  EXPECT_EQ(f.learnt().block_means_n.size(), 10u);
  EXPECT_DOUBLE_EQ(f.reference_load_n(), 90);
}
