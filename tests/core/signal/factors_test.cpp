#include "core/signal/factors.hpp"

#include <cmath>
#include <cstring>
#include <numbers>

#include <gtest/gtest.h>

using namespace insoled::core;

namespace {

constexpr double height_m = 1.70;
constexpr double fs_hz = 100;

force_array equal_loads(double each_n) {
  force_array f;
  f.fill(each_n);
  return f;
}

double deg(double rad) { return rad * 180.0 / std::numbers::pi; }

}  // namespace

TEST(factors, equal_loads_put_the_cop_at_the_sensor_means) {
  const auto g = make_sensor_geometry(height_m);
  factor_stream s(g, fs_hz);
  const auto& v = s.push(equal_loads(5.0));
  EXPECT_DOUBLE_EQ(v.grf_n, 50.0);
  EXPECT_DOUBLE_EQ(v.grf_l_n, 25.0);
  EXPECT_DOUBLE_EQ(v.grf_r_n, 25.0);
  const double l = g.foot_length_m;
  const double mean_y = l * (0.85 + 0.73 + 0.64 + 0.50 + 0.15) / 5;
  EXPECT_NEAR(v.cop_x_m, 0.0, 1e-15);
  EXPECT_NEAR(v.cop_y_m, mean_y, 1e-15);
  EXPECT_NEAR(v.cop_lx_m, -g.hip_width_m / 2, 1e-15);
  EXPECT_NEAR(v.cop_rx_m, g.hip_width_m / 2, 1e-15);
  EXPECT_NEAR(v.cop_ly_m, mean_y, 1e-15);
  EXPECT_NEAR(v.cop_ry_m, mean_y, 1e-15);
  EXPECT_DOUBLE_EQ(v.cop_gradient_deg, 0.0);
  EXPECT_DOUBLE_EQ(v.cop_dot_deg_s, 0.0);
  EXPECT_DOUBLE_EQ(v.cop_w_deg_s, 0.0);
}

TEST(factors, unloaded_foot_keeps_its_last_cop) {
  const auto g = make_sensor_geometry(height_m);
  factor_stream s(g, fs_hz);
  force_array f{};
  f[l_heel] = 10;  // left COP on the heel
  f[r_toe] = 10;   // right COP on the toe
  s.push(f);
  force_array swing_right = f;
  swing_right[r_toe] = 0.3;
  swing_right[r_met1] = 0.3;
  swing_right[r_met5] = 0.3;
  swing_right[r_mid] = 0.3;
  swing_right[r_heel] = 0.3;  // 1.5 N: below the 2 N contact threshold
  const auto& v = s.push(swing_right);
  EXPECT_DOUBLE_EQ(v.cop_rx_m, g.x_m[r_toe]);
  EXPECT_DOUBLE_EQ(v.cop_ry_m, g.y_m[r_toe]);
  EXPECT_DOUBLE_EQ(v.cop_lx_m, g.x_m[l_heel]);
  EXPECT_DOUBLE_EQ(v.grf_r_n, 1.5);
}

TEST(factors, cop_before_any_contact_is_the_sensor_mean) {
  const auto g = make_sensor_geometry(height_m);
  factor_stream s(g, fs_hz);
  const auto& v = s.push(force_array{});
  const double mean_y = g.foot_length_m * (0.85 + 0.73 + 0.64 + 0.50 + 0.15) / 5;
  EXPECT_NEAR(v.cop_lx_m, -g.hip_width_m / 2, 1e-15);
  EXPECT_NEAR(v.cop_ly_m, mean_y, 1e-15);
  EXPECT_NEAR(v.cop_x_m, 0.0, 1e-15);
  EXPECT_NEAR(v.cop_y_m, mean_y, 1e-15);
}

TEST(factors, cop_gradient_is_the_known_angle) {
  const auto g = make_sensor_geometry(height_m);
  factor_stream s(g, fs_hz);
  force_array f{};
  f[l_heel] = 20;  // left COP at y = 0.15 l
  f[r_toe] = 20;   // right COP at y = 0.85 l
  const auto& v = s.push(f);
  const double expected = deg(std::atan((0.85 - 0.15) * g.foot_length_m / g.hip_width_m));
  EXPECT_NEAR(v.cop_gradient_deg, expected, 1e-12);
  // atan(0.7 * 0.152 / 0.191) = atan(0.55707) = 29.1208 degrees, whatever the height.
  EXPECT_NEAR(v.cop_gradient_deg, 29.1208, 1e-4);
}

TEST(factors, cop_dot_and_cop_w_over_a_window_of_known_steps) {
  const auto g = make_sensor_geometry(height_m);
  factor_params p;
  p.window_n = 3;
  factor_stream s(g, fs_hz, p);
  // Alternate the right foot between toe and heel: theta alternates +a, -a, so |COP_dot| = 2a fs.
  force_array toe{}, heel{};
  toe[l_mid] = toe[r_toe] = 10;
  heel[l_mid] = heel[r_heel] = 10;
  std::vector<double> thetas, dots, ws;
  for (int k = 0; k < 6; ++k) {
    const auto& v = s.push(k % 2 == 0 ? toe : heel);
    thetas.push_back(v.cop_gradient_deg);
    dots.push_back(v.cop_dot_deg_s);
    ws.push_back(v.cop_w_deg_s);
  }
  const double step = std::abs(thetas[1] - thetas[0]) * fs_hz;
  EXPECT_DOUBLE_EQ(dots[0], 0.0);
  EXPECT_NEAR(dots[1], -step, 1e-9);
  EXPECT_NEAR(dots[2], step, 1e-9);
  EXPECT_DOUBLE_EQ(ws[0], 0.0);
  EXPECT_NEAR(ws[1], step, 1e-9);
  EXPECT_NEAR(ws[2], 2 * step, 1e-9);  // window 3 holds 0, step, step
  EXPECT_NEAR(ws[3], 3 * step, 1e-9);
  EXPECT_NEAR(ws[4], 3 * step, 1e-9);
  EXPECT_NEAR(ws[5], 3 * step, 1e-9);
}

TEST(factors, gap_restarts_cop_dot_and_the_window) {
  const auto g = make_sensor_geometry(height_m);
  factor_stream s(g, fs_hz);
  force_array toe{}, heel{};
  toe[l_mid] = toe[r_toe] = 10;
  heel[l_mid] = heel[r_heel] = 10;
  s.push(toe);
  EXPECT_GT(s.push(heel).cop_w_deg_s, 0.0);
  const auto& after_gap = s.push(toe, /*gap_before=*/true);
  EXPECT_DOUBLE_EQ(after_gap.cop_dot_deg_s, 0.0);
  EXPECT_DOUBLE_EQ(after_gap.cop_w_deg_s, 0.0);
  const auto& next = s.push(heel);
  EXPECT_DOUBLE_EQ(next.cop_w_deg_s, std::abs(next.cop_dot_deg_s));
}

TEST(factors, sample_gap_is_more_than_one_and_a_half_periods) {
  EXPECT_FALSE(is_sample_gap(1.00, 1.01, 100));
  EXPECT_FALSE(is_sample_gap(1.00, 1.0149, 100));
  EXPECT_TRUE(is_sample_gap(1.00, 1.02, 100));
}

TEST(factors, streaming_and_batch_agree_exactly) {
  recording rec;
  rec.header.height_m = 1.62;
  std::uint32_t x = 12345;
  for (int k = 0; k < 5000; ++k) {
    recorded_sample smp;
    smp.t_s = (k < 2500 ? k : k + 7) / 100.0;  // one gap of seven samples
    for (auto& f : smp.force_n) {
      x = x * 1103515245u + 12345u;
      f = static_cast<double>((x >> 16) % 3000) / 100.0;
    }
    rec.samples.push_back(smp);
  }
  factor_params p;
  p.lowpass_hz = 8;
  const auto batch = compute_factors(rec, p);
  factor_stream s(make_sensor_geometry(1.62), 100, p);
  for (std::size_t i = 0; i < rec.samples.size(); ++i) {
    const auto& v = s.push(rec.samples[i].force_n, i == 2500);
    ASSERT_EQ(std::memcmp(&v, &batch[i], sizeof v), 0) << "sample " << i;
  }
}

TEST(factors, running_window_matches_a_direct_sum) {
  const auto g = make_sensor_geometry(1.80);
  factor_params p;
  p.window_n = 7;
  factor_stream s(g, fs_hz, p);
  std::vector<double> dots;
  std::uint32_t x = 99;
  for (int k = 0; k < 20000; ++k) {
    force_array f;
    for (auto& v : f) {
      x = x * 1664525u + 1013904223u;
      v = static_cast<double>(x >> 20) / 50.0;
    }
    const auto& v = s.push(f);
    dots.push_back(std::abs(v.cop_dot_deg_s));
    double direct = 0;
    for (std::size_t j = dots.size() - std::min<std::size_t>(7, dots.size()); j < dots.size(); ++j) direct += dots[j];
    ASSERT_NEAR(v.cop_w_deg_s, direct, 1e-9 * std::max(1.0, direct)) << k;
  }
}

TEST(factors, lowpass_leaves_a_constant_cop_unchanged_and_smooths_a_step) {
  const auto g = make_sensor_geometry(height_m);
  factor_params p;
  p.lowpass_hz = 5;
  factor_stream s(g, fs_hz, p);
  force_array toe{}, heel{};
  toe[l_mid] = toe[r_toe] = 10;
  heel[l_mid] = heel[r_heel] = 10;
  const double ry_toe = s.push(toe).cop_ry_m;
  EXPECT_NEAR(ry_toe, g.y_m[r_toe], 1e-15);
  const double after_step = s.push(heel).cop_ry_m;
  EXPECT_GT(after_step, g.y_m[r_heel]);  // the filter has not reached the heel yet
  EXPECT_LT(after_step, ry_toe);
  double ry = 0;
  for (int k = 0; k < 200; ++k) ry = s.push(heel).cop_ry_m;
  EXPECT_NEAR(ry, g.y_m[r_heel], 1e-9);
}
