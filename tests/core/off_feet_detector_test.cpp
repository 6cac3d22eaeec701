#include "core/off_feet.hpp"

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

}  // namespace

TEST(off_feet_detector, decides_on_the_mean_load_over_its_window) {
  off_feet_detector d(params(4));
  EXPECT_TRUE(d.push(10));   // mean 10
  EXPECT_TRUE(d.push(50));   // mean 30
  EXPECT_FALSE(d.push(60));  // mean 40
  EXPECT_TRUE(d.push(5));    // mean 31.25
  EXPECT_FALSE(d.push(70));  // window 50, 60, 5, 70: mean 46.25
  EXPECT_TRUE(d.push(0));    // 60, 5, 70, 0: mean 33.75
}

TEST(off_feet_detector, a_walking_dip_is_not_off_feet_but_a_sustained_low_load_is) {
  off_feet_detector d(params(100));
  for (int k = 0; k < 300; ++k) {
    // Walking: one foot at a time, about 0.75 of the standing load on average, dipping to 20 N.
    const double load = k % 50 >= 40 ? 20.0 : 58.0;
    EXPECT_FALSE(d.push(load)) << k;
  }
  bool off = false;
  for (int k = 0; k < 100; ++k) off = d.push(15.0);  // sitting, feet resting
  EXPECT_TRUE(off);
}

TEST(off_feet_detector, reset_restarts_the_window_and_zero_standing_load_disables_it) {
  off_feet_detector d(params(100));
  for (int k = 0; k < 100; ++k) d.push(0);
  d.reset();
  EXPECT_FALSE(d.push(60));
  off_feet_params none = params(10);
  none.standing_load_n = 0;
  off_feet_detector never(none);
  EXPECT_FALSE(never.push(0));
}
