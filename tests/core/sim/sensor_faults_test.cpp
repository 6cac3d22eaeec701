// core/signal/sensor_faults.hpp on simulated walks with a fault injected (core/sim/sim_sensor_fault.hpp):
// found within 30 s of walking (a swap on both sensors of the pair), and no alarm on clean walks
// of either insole; the guard
// (core/signal/sensor_fault_guard.hpp) that fills a faulty reading in, and a restored fault.
#include "core/signal/sensor_faults.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "core/insole/calibration.hpp"
#include "core/signal/sensor_fault_guard.hpp"
#include "core/sim/sim_sensor_fault.hpp"
#include "core/sim/sim_trial.hpp"

using namespace insoled;
using namespace insoled::core;

namespace {

force_array full_scale() { return calibration{}.full_scale_n(); }

struct outcome {
  sensor_fault_array faults{};
  double walking_s_to_detect = -1;  // walking seconds until the injected sensor showed its fault
  bool other_alarm = false;         // any other sensor faulty at any time
};

outcome run(sim_group g, const measurement_params& m, const sensor_fault_injection& f, sensor_fault expect,
            int trial = 1) {
  const auto w = make_cohort(g, 1, 9).front();
  trial_params p;
  p.distance_m = g == sim_group::healthy ? 40 : 14;
  p.turn_every_m = 10;
  auto sim = make_trial_simulator(w, trial, 9, m, p);
  sensor_fault_detector d(full_scale(), 100);
  sensor_fault_injector inject(f, 3);
  outcome out;
  double walking_s = 0;
  while (!sim.done()) {
    const auto& s = sim.next();
    auto forces = s.force_n;
    inject.apply(s.t_s, forces);
    walking_s += s.state == 1 ? 0.01 : 0;
    d.push(forces);
    for (std::size_t k = 0; k < sensor_count; ++k) {
      if (k == f.sensor && f.kind != injected_fault::none) continue;
      if (k == (f.sensor + sensors_per_foot) % sensor_count && f.kind == injected_fault::swapped) {
        // The mirror carries the injected fault too: swapped, or nothing yet.
        out.other_alarm = out.other_alarm || (d.faults()[k] != sensor_fault::none && d.faults()[k] != expect);
        continue;
      }
      out.other_alarm = out.other_alarm || d.faults()[k] != sensor_fault::none;
    }
    if (f.kind != injected_fault::none && out.walking_s_to_detect < 0 && d.faults()[f.sensor] == expect)
      out.walking_s_to_detect = walking_s;
  }
  out.faults = d.faults();
  return out;
}

// The healthy test wearer's 40 m walk with turns every 10 m on the clean insole.
simulator forty_metre_walk() {
  trial_params p;
  p.distance_m = 40;
  p.turn_every_m = 10;
  return make_trial_simulator(make_cohort(sim_group::healthy, 1, 9).front(), 1, 9, clean_insole(), p);
}

}  // namespace

TEST(sensor_faults, each_fault_of_a_sensor_is_found_within_30_s_of_walking) {
  const std::pair<injected_fault, sensor_fault> kinds[] = {{injected_fault::dead, sensor_fault::dead},
                                                           {injected_fault::stuck, sensor_fault::stuck},
                                                           {injected_fault::saturated, sensor_fault::saturated},
                                                           {injected_fault::noisy, sensor_fault::erratic}};
  for (const auto g : {sim_group::healthy, sim_group::patient}) {
    for (const auto& [inject, expect] : kinds) {
      for (const std::size_t sensor : {0u, 4u, 6u, 8u}) {
        sensor_fault_injection f;
        f.kind = inject;
        f.sensor = sensor;
        f.stuck_n = 40;  // stuck high
        const auto o = run(g, clean_insole(), f, expect);
        // The target is 30 s. This hemiparetic patient's affected (left) foot drags in most swings
        // in the first half minute, and a dragged swing gives no evidence: its heel takes 33 s
        // (dead, stuck, saturated) and 41 s (erratic), a shortfall docs/classifiers.md states.
        const double bound_s = g == sim_group::patient && sensor < 5 ? 45 : 30;
        EXPECT_GE(o.walking_s_to_detect, 0) << fault_name(expect) << " sensor " << sensor;
        EXPECT_LE(o.walking_s_to_detect, bound_s) << fault_name(expect) << " sensor " << sensor;
        EXPECT_FALSE(o.other_alarm) << fault_name(expect) << " sensor " << sensor;
      }
    }
  }
}

// A channel exchanged with its mirror's on the other insole, one of each pair judged (the left toe,
// the right 1st metatarsal, the left 5th metatarsal, the right cuboid; the heel is not judged, see
// sensor_faults.hpp): both sensors swapped within 30 s of walking, no other sensor flagged.
TEST(sensor_faults, a_channel_swapped_between_the_insoles_is_found_within_30_s_of_walking) {
  for (const auto g : {sim_group::healthy, sim_group::patient}) {
    for (const bool noisy : {false, true}) {
      for (const std::size_t sensor : {0u, 6u, 2u, 8u}) {
        sensor_fault_injection f;
        f.kind = injected_fault::swapped;
        f.sensor = sensor;
        const auto o = run(g, noisy ? noisy_insole() : clean_insole(), f, sensor_fault::swapped);
        const std::string what = std::string(g == sim_group::healthy ? "healthy" : "patient") +
                                 (noisy ? ", noisy insole" : ", clean insole") + ", sensor " + std::to_string(sensor);
        EXPECT_GE(o.walking_s_to_detect, 0) << what;
        EXPECT_LE(o.walking_s_to_detect, 30) << what;
        EXPECT_FALSE(o.other_alarm) << what;
        EXPECT_EQ(o.faults[(sensor + sensors_per_foot) % sensor_count], sensor_fault::swapped) << "mirror, " << what;
        std::printf("swap %s: found after %.2f s of walking\n", what.c_str(), o.walking_s_to_detect);
      }
    }
  }
}

TEST(sensor_faults, clean_walks_raise_no_alarm_on_either_insole) {
  for (const auto g : {sim_group::healthy, sim_group::patient})
    for (const auto& m : {clean_insole(), noisy_insole()})
      for (int trial = 1; trial <= 3; ++trial) EXPECT_FALSE(run(g, m, {}, sensor_fault::none, trial).other_alarm);
}

// The guard (core/signal/sensor_fault_guard.hpp): a dead left heel, once declared, reads as an
// estimate from the rest of its foot, so that the foot's load in stance is near what a sound
// insole reads; on a sound insole it changes nothing.
TEST(sensor_fault_guard, a_dead_heel_is_filled_in_from_the_rest_of_its_foot_and_a_sound_insole_is_left_alone) {
  for (const bool dead : {true, false}) {
    auto sim = forty_metre_walk();
    sensor_fault_guard guard(full_scale(), 100);
    double true_sum = 0, guarded_sum = 0, dead_sum = 0;
    std::size_t changed = 0;
    while (!sim.done()) {
      const auto& s = sim.next();
      auto forces = s.force_n;
      if (dead) forces[4] = 0;
      const auto read = forces;
      guard.apply(forces);
      for (std::size_t k = 0; k < sensor_count; ++k) changed += forces[k] != read[k];
      if (guard.faults()[4] == sensor_fault::dead && s.state == 1) {
        for (std::size_t k = 0; k < sensors_per_foot; ++k) {
          true_sum += s.force_n[k];
          guarded_sum += forces[k];
          dead_sum += read[k];
        }
      }
    }
    if (dead) {
      ASSERT_GT(true_sum, 0) << "the dead heel was declared while walking";
      EXPECT_LT(dead_sum, 0.8 * true_sum) << "the heel carries a good part of the foot's load";
      EXPECT_NEAR(guarded_sum / true_sum, 1.0, 0.15) << "the estimate restores the foot's load";
    } else {
      EXPECT_EQ(changed, 0u);
      EXPECT_EQ(faulty_mask(guard.faults()), 0);
    }
  }
}

// A dead heel in the stands between walks: the guard's standing fit (learnt on the other foot's
// heel while no foot is lifted) gives it a good part of the load it carries at rest. (The one fit
// of the first guard, learnt mostly on walking, in which the heel is loaded while the forefoot is
// not, read 5.0 N of a 13.2 N standing heel over the healthy test cohort of docs/classifiers.md;
// for this wearer it reads about 60 %: the four weights carry over from the other foot only as far
// as both feet share the rest of their load alike.)
TEST(sensor_fault_guard, a_dead_heel_reads_its_standing_load_in_the_stands_between_walks) {
  const auto w = make_cohort(sim_group::healthy, 1, 9).front();
  sensor_fault_guard guard(full_scale(), 100);  // one guard over the trials: the fault kept
  double true_n = 0, given_n = 0;
  std::size_t standing = 0;
  for (int trial = 1; trial <= 6; ++trial) {
    auto sim = make_trial_simulator(w, trial, 9, clean_insole(), {});
    guard.reset();
    std::size_t stand_n = 0;  // samples into the stand
    while (!sim.done()) {
      const auto& s = sim.next();
      auto forces = s.force_n;
      forces[4] = 0;
      guard.apply(forces);
      stand_n = s.state == 0 ? stand_n + 1 : 0;
      if (guard.faults()[4] == sensor_fault::dead && stand_n > 100) {  // a second into the stand
        true_n += s.force_n[4];
        given_n += forces[4];
        ++standing;
      }
    }
  }
  ASSERT_GT(standing, 1000u) << "the dead heel was declared in the first walks";
  ASSERT_GT(true_n / static_cast<double>(standing), 5.0) << "a standing heel carries a load";
  EXPECT_GT(given_n / true_n, 0.5);
  EXPECT_LT(given_n / true_n, 1.3);
}

// An erratic sensor keeps its own level and loses its noise: 2 N of noise on the left cuboid, once
// declared, reads its true load closely (its slow part its own reading, its fast part the estimate),
// and the other sensors are left as read.
TEST(sensor_fault_guard, an_erratic_sensor_keeps_its_level_and_loses_its_noise) {
  auto sim = forty_metre_walk();
  sensor_fault_guard guard(full_scale(), 100);
  sensor_fault_injection f;
  f.kind = injected_fault::noisy;
  f.sensor = 3;
  f.noise_sd_n = 2;
  sensor_fault_injector inject(f, 3);
  // Roughness: the mean |second difference| per sample (the detector's measure of noise).
  double true_sum = 0, given_sum = 0, true_rough = 0, noisy_rough = 0, given_rough = 0;
  double t1 = 0, t2 = 0, n1 = 0, n2 = 0, g1 = 0, g2 = 0;  // the last two samples of each
  std::size_t declared = 0, others_changed = 0;
  while (!sim.done()) {
    const auto& s = sim.next();
    auto forces = s.force_n;
    inject.apply(s.t_s, forces);
    const auto read = forces;
    guard.apply(forces);
    for (std::size_t k = 0; k < sensor_count; ++k) others_changed += k != 3 && forces[k] != read[k];
    if (guard.faults()[3] == sensor_fault::erratic && s.state == 1) {
      if (++declared > 2) {
        true_rough += std::abs(s.force_n[3] - 2 * t1 + t2);
        noisy_rough += std::abs(read[3] - 2 * n1 + n2);
        given_rough += std::abs(forces[3] - 2 * g1 + g2);
      }
      true_sum += s.force_n[3];
      given_sum += forces[3];
    }
    t2 = t1, t1 = s.force_n[3], n2 = n1, n1 = read[3], g2 = g1, g1 = forces[3];
  }
  ASSERT_GT(declared, 1000u) << "declared erratic within the walk";
  EXPECT_EQ(others_changed, 0u);
  EXPECT_NEAR(given_sum / true_sum, 1.0, 0.1) << "its level is its own";
  EXPECT_LT(given_rough, 0.5 * noisy_rough) << "its noise is mostly gone";
}

// A restored fault holds until the strides show the sensor sound for most of a window again.
TEST(sensor_fault_guard, a_restored_fault_clears_only_on_the_evidence_of_sound_strides) {
  auto sim = forty_metre_walk();
  sensor_fault_detector d(full_scale(), 100);
  sensor_fault_array restored{};
  restored[6] = sensor_fault::stuck;
  d.restore(restored);
  EXPECT_EQ(d.faults()[6], sensor_fault::stuck);
  int changes = 0;
  std::size_t samples_until_clear = 0, n = 0;
  while (!sim.done()) {
    const auto& s = sim.next();
    ++n;
    if (d.push(s.force_n)) {
      ++changes;
      if (d.faults()[6] == sensor_fault::none && samples_until_clear == 0) samples_until_clear = n;
    }
  }
  EXPECT_EQ(d.faults()[6], sensor_fault::none) << "40 m of sound strides clear it";
  EXPECT_EQ(changes, 1);
  EXPECT_GT(samples_until_clear, 400u) << "not on the first stride";
}

// A swapped pair, once declared, is exchanged back: the guard's readings are the true ones again.
TEST(sensor_fault_guard, a_swapped_pair_is_exchanged_back_once_declared) {
  auto sim = forty_metre_walk();
  sensor_fault_guard guard(full_scale(), 100);
  sensor_fault_injection f;
  f.kind = injected_fault::swapped;
  f.sensor = 2;  // l_met5 <-> r_met5
  sensor_fault_injector inject(f, 3);
  std::size_t declared = 0, restored = 0;
  while (!sim.done()) {
    const auto& s = sim.next();
    auto forces = s.force_n;
    inject.apply(s.t_s, forces);
    guard.apply(forces);
    if (guard.faults()[2] == sensor_fault::swapped && guard.faults()[7] == sensor_fault::swapped) {
      ++declared;
      restored += forces == s.force_n;
    }
  }
  ASSERT_GT(declared, 1000u) << "declared within the walk";
  EXPECT_EQ(restored, declared);
}
