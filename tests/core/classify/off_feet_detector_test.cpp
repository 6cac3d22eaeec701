#include "core/classify/off_feet.hpp"

#include <gtest/gtest.h>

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

// Pushes `seconds` x 100 samples of `load_n`; true iff the last one was off feet.
bool hold(off_feet_detector& d, double load_n, int seconds, bool method_walking = false) {
  bool off = false;
  for (int k = 0; k < 100 * seconds; ++k) off = d.push(load_n, method_walking);
  return off;
}

}  // namespace

TEST(off_feet_detector, decides_on_the_mean_load_over_its_window) {
  off_feet_detector d(params(4));
  EXPECT_TRUE(d.push(10, false));   // mean 10
  EXPECT_TRUE(d.push(50, false));   // mean 30
  EXPECT_FALSE(d.push(60, false));  // mean 40
  EXPECT_TRUE(d.push(5, false));    // mean 31.25
  EXPECT_FALSE(d.push(70, false));  // window 50, 60, 5, 70: mean 46.25
  EXPECT_TRUE(d.push(0, false));    // 60, 5, 70, 0: mean 33.75
}

TEST(off_feet_detector, a_walking_dip_is_not_off_feet_but_a_sustained_low_load_is) {
  off_feet_detector d(params(100));
  for (int k = 0; k < 300; ++k) {
    // Walking: one foot at a time, about 0.75 of the standing load on average, dipping to 20 N.
    const double load = k % 50 >= 40 ? 20.0 : 58.0;
    EXPECT_FALSE(d.push(load, false)) << k;
  }
  bool off = false;
  for (int k = 0; k < 100; ++k) off = d.push(15.0, false);  // sitting, feet resting
  EXPECT_TRUE(off);
}

TEST(off_feet_detector, reset_restarts_the_window_and_zero_standing_load_disables_it) {
  off_feet_detector d(params(100));
  for (int k = 0; k < 100; ++k) d.push(0, false);
  d.reset();
  EXPECT_FALSE(d.push(60, false));
  off_feet_params none = params(10);
  none.standing_load_n = 0;
  off_feet_detector never(none);
  EXPECT_FALSE(never.push(0, false));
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
