#include "core/wire/device_time.hpp"

#include <gtest/gtest.h>

using insoled::core::device_time;

TEST(device_time, counts_from_the_first_frame) {
  device_time d;
  EXPECT_EQ(d.elapsed_ms(123456), 0);
  EXPECT_EQ(d.elapsed_ms(123466), 10);
  EXPECT_EQ(d.elapsed_ms(123496), 40);  // a gap keeps its length
  EXPECT_EQ(d.clock_resets(), 0u);
}

TEST(device_time, wrap_of_the_32_bit_clock_is_seamless) {
  device_time d;
  EXPECT_EQ(d.elapsed_ms(4294967290u), 0);
  EXPECT_EQ(d.elapsed_ms(4u), 10);
  EXPECT_EQ(d.elapsed_ms(14u), 20);
  EXPECT_EQ(d.clock_resets(), 0u);
}

TEST(device_time, restart_or_repeat_continues_one_period_later) {
  device_time d;
  d.elapsed_ms(50000);
  EXPECT_EQ(d.elapsed_ms(50010), 10);
  EXPECT_EQ(d.elapsed_ms(50010), 20);  // repeated stamp
  EXPECT_EQ(d.elapsed_ms(3), 30);      // device restarted
  EXPECT_EQ(d.elapsed_ms(13), 40);
  EXPECT_EQ(d.clock_resets(), 2u);
}
