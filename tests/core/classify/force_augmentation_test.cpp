#include "core/classify/force_augmentation.hpp"

#include <gtest/gtest.h>

#include "tests/support/synthetic_gait.hpp"

using namespace insoled::core;
using insoled::test::gait_shape;
using insoled::test::synthetic_gait;

namespace {

recording gait() { return synthetic_gait(gait_shape{}, "trial"); }

}  // namespace

TEST(force_augmentation, off_keeps_forces_times_labels_and_header) {
  const auto rec = gait();
  const force_augmentation none;
  EXPECT_FALSE(none.enabled());
  const auto out = augment_forces(rec, none, 3);
  ASSERT_EQ(out.samples.size(), rec.samples.size());
  EXPECT_EQ(out.header.height_m, rec.header.height_m);
  EXPECT_EQ(out.name, "trial (augmented)");
  for (std::size_t i = 0; i < rec.samples.size(); ++i) {
    EXPECT_EQ(out.samples[i].force_n, rec.samples[i].force_n) << i;
    EXPECT_EQ(out.samples[i].t_s, rec.samples[i].t_s);
    EXPECT_EQ(out.samples[i].reference, rec.samples[i].reference);
  }
}

TEST(force_augmentation, is_the_same_for_a_seed_and_differs_between_seeds) {
  const auto rec = gait();
  force_augmentation aug;
  aug.sensor_gain_spread = 0.5;
  aug.offset_max_n = 2;
  aug.dead_sensor_chance = 0.5;
  aug.noise_sd_n = 0.5;
  const auto a = augment_forces(rec, aug, 11), b = augment_forces(rec, aug, 11), c = augment_forces(rec, aug, 12);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < rec.samples.size(); ++i) {
    ASSERT_EQ(a.samples[i].force_n, b.samples[i].force_n) << i;
    differ += a.samples[i].force_n != c.samples[i].force_n;
  }
  EXPECT_GT(differ, rec.samples.size() / 2);
}

TEST(force_augmentation, a_preload_is_a_constant_per_sensor_within_its_range) {
  const auto rec = gait();
  force_augmentation aug;
  aug.offset_max_n = 2;
  const auto out = augment_forces(rec, aug, 5);
  force_array first{};
  for (std::size_t k = 0; k < sensor_count; ++k) first[k] = out.samples[0].force_n[k] - rec.samples[0].force_n[k];
  double largest = 0;
  for (std::size_t k = 0; k < sensor_count; ++k) {
    EXPECT_GE(first[k], 0);
    EXPECT_LE(first[k], 2);
    largest = std::max(largest, first[k]);
  }
  EXPECT_GT(largest, 0.5);  // ten draws from [0, 2]
  for (std::size_t i = 0; i < rec.samples.size(); ++i)
    for (std::size_t k = 0; k < sensor_count; ++k)
      ASSERT_NEAR(out.samples[i].force_n[k] - rec.samples[i].force_n[k], first[k], 1e-9) << i << " " << k;
}

TEST(force_augmentation, a_gain_is_a_constant_per_sensor_within_its_range) {
  const auto rec = gait();
  force_augmentation aug;
  aug.sensor_gain_spread = 0.5;
  const auto out = augment_forces(rec, aug, 5);
  std::array<double, sensor_count> gain{};
  std::size_t unequal = 0;
  for (std::size_t i = 0; i < rec.samples.size(); ++i)
    for (std::size_t k = 0; k < sensor_count; ++k) {
      const double f = rec.samples[i].force_n[k];
      if (f < 1) continue;
      const double g = out.samples[i].force_n[k] / f;
      if (gain[k] == 0) gain[k] = g;
      ASSERT_NEAR(g, gain[k], 1e-9) << i << " " << k;
      EXPECT_GE(g, 1 / 1.5 - 1e-12);
      EXPECT_LE(g, 1.5 + 1e-12);
    }
  for (std::size_t k = 1; k < sensor_count; ++k) unequal += gain[k] != gain[0];
  EXPECT_GT(unequal, 0u);
}

TEST(force_augmentation, a_dead_sensor_reads_zero_throughout_one_per_foot) {
  const auto rec = gait();
  force_augmentation aug;
  aug.dead_sensor_chance = 1;
  const auto out = augment_forces(rec, aug, 9);
  for (std::size_t foot = 0; foot < 2; ++foot) {
    std::size_t dead = 0;
    for (std::size_t k = foot * sensors_per_foot; k < (foot + 1) * sensors_per_foot; ++k) {
      bool all_zero = true, unchanged = true;
      for (std::size_t i = 0; i < rec.samples.size(); ++i) {
        all_zero = all_zero && out.samples[i].force_n[k] == 0;
        unchanged = unchanged && out.samples[i].force_n[k] == rec.samples[i].force_n[k];
      }
      dead += all_zero;
      EXPECT_TRUE(all_zero || unchanged) << k;
    }
    EXPECT_EQ(dead, 1u) << "foot " << foot;
  }
}

TEST(force_augmentation, a_stuck_sensor_holds_one_level_up_to_twice_its_peak_one_fault_per_foot) {
  const auto rec = gait();
  force_augmentation aug;
  aug.stuck_sensor_chance = 1;
  std::size_t above_peak = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto out = augment_forces(rec, aug, seed);
    for (std::size_t foot = 0; foot < 2; ++foot) {
      std::size_t stuck = 0;
      for (std::size_t k = foot * sensors_per_foot; k < (foot + 1) * sensors_per_foot; ++k) {
        double peak_n = 0;
        bool constant = true, unchanged = true;
        for (std::size_t i = 0; i < rec.samples.size(); ++i) {
          peak_n = std::max(peak_n, rec.samples[i].force_n[k]);
          constant = constant && out.samples[i].force_n[k] == out.samples[0].force_n[k];
          unchanged = unchanged && out.samples[i].force_n[k] == rec.samples[i].force_n[k];
        }
        ASSERT_TRUE(constant || unchanged) << seed << " " << k;
        if (!constant) continue;
        ++stuck;
        EXPECT_GE(out.samples[0].force_n[k], 0);
        EXPECT_LE(out.samples[0].force_n[k], 2 * peak_n);
        above_peak += out.samples[0].force_n[k] > peak_n;
      }
      EXPECT_EQ(stuck, 1u) << "seed " << seed << " foot " << foot;
    }
  }
  EXPECT_GT(above_peak, 5u);  // 40 levels drawn from [0, 2] x the peak
  EXPECT_LT(above_peak, 35u);
}

TEST(force_augmentation, dead_and_stuck_share_a_foots_one_fault_and_stuck_off_draws_as_before) {
  const auto rec = gait();
  force_augmentation both;
  both.dead_sensor_chance = 0.5;
  both.stuck_sensor_chance = 0.5;
  std::size_t dead = 0, stuck = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto out = augment_forces(rec, both, seed);
    for (std::size_t foot = 0; foot < 2; ++foot) {
      std::size_t faults = 0;
      for (std::size_t k = foot * sensors_per_foot; k < (foot + 1) * sensors_per_foot; ++k) {
        bool constant = true;
        for (const auto& s : out.samples) constant = constant && s.force_n[k] == out.samples[0].force_n[k];
        if (!constant) continue;
        ++faults;
        (out.samples[0].force_n[k] == 0 ? dead : stuck) += 1;
      }
      EXPECT_EQ(faults, 1u) << "seed " << seed << " foot " << foot;
    }
  }
  EXPECT_GT(dead, 5u);
  EXPECT_GT(stuck, 5u);
  // Stuck off: the same copy as before the option existed (the draws of the other parts unmoved).
  force_augmentation dead_only;
  dead_only.dead_sensor_chance = 0.5;
  dead_only.noise_sd_n = 0.5;
  dead_only.sensor_gain_spread = 0.3;
  force_augmentation with_zero_stuck = dead_only;
  with_zero_stuck.stuck_sensor_chance = 0;
  const auto a = augment_forces(rec, dead_only, 7), b = augment_forces(rec, with_zero_stuck, 7);
  for (std::size_t i = 0; i < rec.samples.size(); ++i) ASSERT_EQ(a.samples[i].force_n, b.samples[i].force_n) << i;
}

TEST(force_augmentation, noise_touches_loaded_sensors_only_and_stays_non_negative) {
  auto rec = gait();
  for (std::size_t i = 0; i < rec.samples.size(); i += 7) rec.samples[i].force_n[3] = 0;  // unloaded readings
  force_augmentation aug;
  aug.noise_sd_n = 1;
  const auto out = augment_forces(rec, aug, 4);
  std::size_t changed = 0, loaded = 0;
  for (std::size_t i = 0; i < rec.samples.size(); ++i)
    for (std::size_t k = 0; k < sensor_count; ++k) {
      const double before = rec.samples[i].force_n[k], after = out.samples[i].force_n[k];
      EXPECT_GE(after, 0);
      if (before == 0) {
        ASSERT_EQ(after, 0) << i << " " << k;
      } else {
        ++loaded;
        changed += after != before;
      }
    }
  EXPECT_GT(changed, loaded * 9 / 10);
}
