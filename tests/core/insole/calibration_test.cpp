#include "core/insole/calibration.hpp"

#include <gtest/gtest.h>

using namespace insoled::core;

TEST(calibration, default_divider_model) {
  const calibration cal;
  EXPECT_DOUBLE_EQ(cal.to_newtons(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(cal.to_newtons(3, 2048), 25.0 * 2048 / 2047);
  EXPECT_DOUBLE_EQ(cal.to_newtons(9, 1000), 25.0 * 1000 / 3095);
}

TEST(calibration, saturated_counts_clamp_to_4094) {
  const calibration cal;
  EXPECT_DOUBLE_EQ(cal.to_newtons(0, 4095), 25.0 * 4094);
  EXPECT_DOUBLE_EQ(cal.to_newtons(0, 4094), 25.0 * 4094);
}

TEST(calibration, per_sensor_f0) {
  std::array<sensor_calibration, sensor_count> s{};
  s[2].f0_n = 40.0;
  const calibration cal(s);
  EXPECT_DOUBLE_EQ(cal.to_newtons(2, 1000), 40.0 * 1000 / 3095);
  EXPECT_DOUBLE_EQ(cal.to_newtons(1, 1000), 25.0 * 1000 / 3095);
}

TEST(calibration, table_interpolates_linearly_and_clamps) {
  std::array<sensor_calibration, sensor_count> s{};
  s[5].table = {{100, 1.0}, {1100, 11.0}, {2100, 31.0}};
  const calibration cal(s);
  EXPECT_DOUBLE_EQ(cal.to_newtons(5, 600), 6.0);
  EXPECT_DOUBLE_EQ(cal.to_newtons(5, 1600), 21.0);
  EXPECT_DOUBLE_EQ(cal.to_newtons(5, 50), 1.0);
  EXPECT_DOUBLE_EQ(cal.to_newtons(5, 4000), 31.0);
  EXPECT_DOUBLE_EQ(cal.to_newtons(5, 1100), 11.0);
}

TEST(calibration, to_adc_round_trips_counts) {
  const calibration cal;
  for (int a : {0, 1, 17, 500, 2047, 3000, 4000, 4094}) {
    EXPECT_EQ(cal.to_adc(0, cal.to_newtons(0, static_cast<std::uint16_t>(a))), a);
  }
  EXPECT_EQ(cal.to_adc(0, 1e9), 4094);
  EXPECT_EQ(cal.to_adc(0, -3.0), 0);
}
