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

TEST(device_time, a_glitched_stamp_between_consecutive_seqs_makes_no_gap) {
  device_time d;
  EXPECT_EQ(d.elapsed_ms(2980, 298), 0);
  EXPECT_EQ(d.elapsed_ms(2990, 299), 10);
  EXPECT_EQ(d.elapsed_ms(5, 300), 20);     // the glitch: one period on
  EXPECT_EQ(d.elapsed_ms(3010, 301), 30);  // the clock carries on; no 3 s gap
  EXPECT_EQ(d.elapsed_ms(3020, 302), 40);
  EXPECT_EQ(d.clock_resets(), 1u);
  EXPECT_EQ(d.elapsed_ms(9020, 303), 50);  // a jump with the next seq is a glitch too
  EXPECT_EQ(d.elapsed_ms(3040, 304), 60);
}

TEST(device_time, a_gap_in_seq_keeps_the_clock_step_and_a_restart_with_consecutive_seq_rebases) {
  device_time d;
  d.elapsed_ms(1000, 10);
  EXPECT_EQ(d.elapsed_ms(4000, 310), 3000);  // 299 samples lost: the gap is real
  EXPECT_EQ(d.elapsed_ms(7, 311), 3010);     // the device clock restarted ...
  EXPECT_EQ(d.elapsed_ms(17, 312), 3020);    // ... and stays on its new base
  EXPECT_EQ(d.elapsed_ms(27, 313), 3030);
  EXPECT_EQ(d.clock_resets(), 1u);
}
