#include "core/signal/swing_zero.hpp"

#include <gtest/gtest.h>

#include "core/signal/factors.hpp"
#include "tests/support/synthetic_gait.hpp"

using namespace insoled::core;
using insoled::test::gait_shape;
using insoled::test::synthetic_gait;

namespace {

recording preloaded(const recording& rec, double offset_n) {
  recording out = rec;
  for (auto& s : out.samples)
    for (auto& f : s.force_n) f += offset_n;
  return out;
}

}  // namespace

TEST(swing_zero, learns_a_preload_in_the_first_swings_and_takes_it_off) {
  const auto rec = synthetic_gait(gait_shape{}, "trial");
  const auto pre = preloaded(rec, 1.5);
  swing_zero z(0.3, 100);
  std::size_t walking = 0, close = 0;
  for (std::size_t i = 0; i < pre.samples.size(); ++i) {
    const auto out = z.push(pre.samples[i].force_n);
    // Once the walk is two strides old, the corrected readings are the clean ones (which carry
    // up to 0.1 N of noise in the swing, the smallest of which is the zero: 1.5 - ~0.1).
    if (rec.samples[i].reference != state::walking || rec.samples[i].t_s < gait_shape{}.stand_s + 2.5) continue;
    for (std::size_t k = 0; k < sensor_count; ++k) {
      ++walking;
      close += std::abs(out[k] - rec.samples[i].force_n[k]) < 0.15;
    }
  }
  ASSERT_GT(walking, 0u);
  EXPECT_GT(close, walking * 99 / 100);
  for (std::size_t k = 0; k < sensor_count; ++k) {
    EXPECT_GT(z.zero_n(k), 1.3) << k;
    EXPECT_LE(z.zero_n(k), 1.5) << k;
  }
}

TEST(swing_zero, standing_alone_or_without_a_preload_changes_nothing) {
  gait_shape standing;
  standing.walk_s = 0;
  const auto rec = synthetic_gait(standing, "standing");
  swing_zero z(0.3, 100);
  for (const auto& s : rec.samples) ASSERT_EQ(z.push(s.force_n), s.force_n);
  const auto walk = synthetic_gait(gait_shape{}, "trial");
  swing_zero w(0.3, 100);  // swing readings of up to 0.1 N: noise, below min_zero_n
  for (const auto& s : walk.samples) ASSERT_EQ(w.push(s.force_n), s.force_n);
}

TEST(swing_zero, a_weight_shift_held_longer_than_a_swing_teaches_nothing) {
  // Standing on the right foot for 3 s with the left at 4 N per sensor: not a swing.
  swing_zero z(0.3, 100);
  const force_array shifted = {4, 4, 4, 4, 4, 20, 20, 20, 20, 20};
  for (int i = 0; i < 300; ++i) z.push(shifted);
  const force_array both = {10, 10, 10, 10, 10, 10, 10, 10, 10, 10};
  EXPECT_EQ(z.push(both), both);
  for (std::size_t k = 0; k < sensor_count; ++k) EXPECT_EQ(z.zero_n(k), 0) << k;
}

TEST(swing_zero, a_zero_is_at_most_a_preload) {
  swing_zero z(0.3, 100);
  const force_array swing = {0, 5, 0, 0, 0, 30, 30, 30, 30, 30};  // 5 N on the left met1: a swing
  for (int i = 0; i < 40; ++i) z.push(swing);
  z.push({10, 10, 10, 10, 10, 10, 10, 10, 10, 10});
  EXPECT_EQ(z.zero_n(1), swing_zero::max_zero_n);
  EXPECT_EQ(z.zero_n(0), 0);
  EXPECT_EQ(z.zero_n(5), 0);
  // 0.2 N in a swing is noise: no zero.
  swing_zero n(0.3, 100);
  for (int i = 0; i < 40; ++i) n.push({0.2, 0.2, 0.2, 0.2, 0.2, 30, 30, 30, 30, 30});
  n.push({10, 10, 10, 10, 10, 10, 10, 10, 10, 10});
  EXPECT_EQ(n.zero_n(0), 0);
}

TEST(factors, with_the_swing_zero_a_preloaded_walk_has_the_clean_walks_factors) {
  const auto rec = synthetic_gait(gait_shape{}, "trial");
  factor_params p;
  p.contact_n = 5;
  p.swing_zero_ratio = 0.3;
  const auto clean = compute_factors(rec, p);
  const auto pre = compute_factors(preloaded(rec, 1.5), p);
  factor_params off = p;
  off.swing_zero_ratio = 0;
  const auto raw = compute_factors(preloaded(rec, 1.5), off);
  double err_zeroed = 0, err_raw = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < rec.samples.size(); ++i) {
    if (rec.samples[i].reference != state::walking || rec.samples[i].t_s < gait_shape{}.stand_s + 2.5) continue;
    ++n;
    err_zeroed += std::abs(pre[i].cop_ly_m - clean[i].cop_ly_m) + std::abs(pre[i].grf_n - clean[i].grf_n) / 100;
    err_raw += std::abs(raw[i].cop_ly_m - clean[i].cop_ly_m) + std::abs(raw[i].grf_n - clean[i].grf_n) / 100;
  }
  ASSERT_GT(n, 0u);
  EXPECT_LT(err_zeroed, 0.1 * err_raw);
}
