#include "core/insole/sensor_layout.hpp"

#include <gtest/gtest.h>

using namespace insoled::core;

TEST(sensor_layout, positions_follow_protocol_for_height) {
  const auto g = make_sensor_geometry(2.0);
  EXPECT_DOUBLE_EQ(g.hip_width_m, 0.382);
  EXPECT_DOUBLE_EQ(g.foot_length_m, 0.304);
  EXPECT_DOUBLE_EQ(g.foot_width_m, 0.11);
  EXPECT_DOUBLE_EQ(g.x_m[l_toe], -0.191 + 0.0275);
  EXPECT_DOUBLE_EQ(g.x_m[l_met5], -0.191 - 0.0275);
  EXPECT_DOUBLE_EQ(g.x_m[l_heel], -0.191);
  EXPECT_DOUBLE_EQ(g.x_m[r_toe], 0.191 - 0.0275);
  EXPECT_DOUBLE_EQ(g.x_m[r_mid], 0.191 + 0.0275);
  EXPECT_DOUBLE_EQ(g.x_m[r_heel], 0.191);
  EXPECT_DOUBLE_EQ(g.y_m[l_toe], 0.304 * 0.85);
  EXPECT_DOUBLE_EQ(g.y_m[r_met1], 0.304 * 0.73);
  EXPECT_DOUBLE_EQ(g.y_m[l_met5], 0.304 * 0.64);
  EXPECT_DOUBLE_EQ(g.y_m[r_mid], 0.304 * 0.50);
  EXPECT_DOUBLE_EQ(g.y_m[l_heel], 0.304 * 0.15);
}

TEST(sensor_layout, feet_mirror_each_other) {
  const auto g = make_sensor_geometry(1.67);
  for (std::size_t i = 0; i < sensors_per_foot; ++i) {
    EXPECT_DOUBLE_EQ(g.x_m[i], -g.x_m[i + sensors_per_foot]);
    EXPECT_DOUBLE_EQ(g.y_m[i], g.y_m[i + sensors_per_foot]);
  }
}
