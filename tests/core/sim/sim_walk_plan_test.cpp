// Turns, hesitations and the pace of a walk (core/sim_walk_plan): seeded plans and trials.
#include "core/sim/sim_walk_plan.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "core/sim/sim_trial.hpp"

using namespace insoled;

namespace {

// Longest run of walking-labelled samples with both feet above 10 N (s).
double longest_double_support_in_walking(const core::recording& rec) {
  int best = 0, run = 0;
  for (const auto& s : rec.samples) {
    double l = 0, r = 0;
    for (std::size_t k = 0; k < 5; ++k) l += s.force_n[k], r += s.force_n[5 + k];
    run = (s.reference == core::state::walking && l > 10 && r > 10) ? run + 1 : 0;
    best = std::max(best, run);
  }
  return best / 100.0;
}

}  // namespace

TEST(sim_walk_plan, plan_time_runs_slower_inside_warps_and_never_backwards) {
  core::seeded_rng rng(7);
  const auto w = core::make_wearer(core::sim_group::healthy, "H01", rng);
  const auto p = core::make_walk_plan(w, 30, 1, rng, 6);
  ASSERT_GE(p.turns, 3);
  ASSERT_FALSE(p.warps.empty());
  double last = -1;
  for (double t = 0; t < p.duration_s(); t += 0.01) {
    const double pt = core::plan_time(p, t);
    EXPECT_GE(pt, last);
    last = pt;
  }
  EXPECT_NEAR(core::plan_time(p, p.duration_s()), p.end_s, 1e-9);
  EXPECT_GT(p.duration_s(), p.end_s);
}

TEST(sim_walk_plan, a_straight_trial_has_no_turns_and_a_walk_with_turns_has_more_steps) {
  core::seeded_rng a(3), b(3);
  const auto w = core::make_wearer(core::sim_group::healthy, "H01", a);
  (void)core::make_wearer(core::sim_group::healthy, "H01", b);
  const auto straight = core::make_walk_plan(w, 20, 1, a);
  const auto turning = core::make_walk_plan(w, 20, 1, b, 5);
  EXPECT_EQ(straight.turns, 0);
  EXPECT_TRUE(straight.warps.empty());
  EXPECT_EQ(turning.turns, 3);
  EXPECT_GT(turning.steps, straight.steps + 6);
}

TEST(sim_walk_plan, turns_are_walking_with_long_double_support) {
  // Real gaitpdb-ga turns: 0.4-0.9 s with both feet loaded while the trunk keeps moving.
  core::trial_params tp;
  tp.distance_m = 20;
  tp.turn_every_m = 5;
  int long_ones = 0;
  for (const auto& w : core::make_cohort(core::sim_group::healthy, 6, 11)) {
    const auto rec = core::simulate_trial(w, 1, 11, core::clean_insole(), tp);
    int changes = 0;
    for (std::size_t i = 1; i < rec.samples.size(); ++i)
      changes += rec.samples[i].reference != rec.samples[i - 1].reference;
    EXPECT_EQ(changes, 2) << w.subject;  // stand, walk (turns included), stand
    long_ones += longest_double_support_in_walking(rec) >= 0.4;
  }
  EXPECT_GE(long_ones, 3);
}

TEST(sim_walk_plan, patients_hesitate_now_and_then_healthy_wearers_do_not) {
  int patient_hesitations = 0, healthy_hesitations = 0;
  core::seeded_rng rng(5);
  for (int i = 0; i < 20; ++i) {
    const auto p = core::make_wearer(core::sim_group::patient, "P", rng);
    const auto h = core::make_wearer(core::sim_group::healthy, "H", rng);
    patient_hesitations += core::make_walk_plan(p, 5, 1, rng).hesitations;
    healthy_hesitations += core::make_walk_plan(h, 5, 1, rng).hesitations;
  }
  EXPECT_GE(patient_hesitations, 3);
  EXPECT_LE(patient_hesitations, 20);
  EXPECT_EQ(healthy_hesitations, 0);
}

TEST(sim_walk_plan, stride_time_varies_by_a_few_percent) {
  // Real stride-time CV: about 2-3 % for healthy adults, 3-6 % in PD (gaitpdb-ga: 1.4-3.7 % and
  // 2.6-7.8 %, robust estimate). Measured here on the plan's heel strikes of one foot.
  for (const auto group : {core::sim_group::healthy, core::sim_group::patient}) {
    core::seeded_rng rng(9);
    double cv_sum = 0;
    int n = 0;
    for (int i = 0; i < 10; ++i) {
      const auto w = core::make_wearer(group, "S", rng);
      const auto p = core::make_walk_plan(w, group == core::sim_group::healthy ? 60 : 20, 1, rng);
      const auto& st = p.stances[0];
      std::vector<double> cycles;
      for (std::size_t k = 2; k < st.size(); ++k) cycles.push_back(st[k].heel_strike_s - st[k - 1].heel_strike_s);
      double m = 0, v = 0;
      for (double c : cycles) m += c;
      m /= static_cast<double>(cycles.size());
      for (double c : cycles) v += (c - m) * (c - m);
      cv_sum += std::sqrt(v / static_cast<double>(cycles.size())) / m;
      ++n;
    }
    const double cv = 100 * cv_sum / n;
    if (group == core::sim_group::healthy) {
      EXPECT_GT(cv, 1.8);
      EXPECT_LT(cv, 3.5);
    } else {
      EXPECT_GT(cv, 3.0);
      EXPECT_LT(cv, 7.0);
    }
  }
}

// wearer::shuffled_turns (issue 13 part 3, `simulate trials --pd-turns`): what the default patient
// model called standing in real Parkinsonian walking (gaitpdb-ga GaPt03-07).
TEST(sim_walk_plan, shuffled_turns_are_quick_short_steps_with_short_swings_a_sliding_foot_and_freezing) {
  int turns = 0, turn_stances = 0, short_swings = 0, slides = 0, freezes = 0;
  double turn_stance_load = 0, straight_stance_load = 0;
  int straight_stances = 0;
  for (int seed = 1; seed <= 20; ++seed) {
    core::seeded_rng a(seed), b(seed);
    auto w = core::make_wearer(core::sim_group::patient, "D01", a, core::patient_type::parkinsonian);
    (void)core::make_wearer(core::sim_group::patient, "D01", b, core::patient_type::parkinsonian);
    // Off (the default), the plan is the one drawn before the setting existed.
    const auto plain = core::make_walk_plan(w, 20, 1, b, 5);
    int plain_turn_stances = 0;
    for (const auto& foot : plain.stances)
      for (const auto& s : foot) {
        plain_turn_stances += s.turning;
        EXPECT_FALSE(s.slide_flat);
      }
    EXPECT_LE(plain_turn_stances, plain.turns * 5) << "without the setting a turn is 3-5 steps";
    w.shuffled_turns = true;
    const auto p = core::make_walk_plan(w, 20, 1, a, 5);
    turns += p.turns;
    for (const auto& foot : p.stances)
      for (std::size_t k = 0; k + 1 < foot.size(); ++k) {
        const auto& s = foot[k];
        if (!s.turning) {
          EXPECT_FALSE(s.slide_flat) << "slides only in turns";
          straight_stance_load += s.load_scale;
          ++straight_stances;
          continue;
        }
        ++turn_stances;
        turn_stance_load += s.load_scale;
        const double swing = foot[k + 1].heel_strike_s - s.foot_off_s;
        short_swings += swing <= 0.25 + 1e-9;
        if (s.slide_flat) {
          ++slides;
          EXPECT_GE(s.drag_load_n, 0.05 * w.standing_load_n - 1e-9);
          EXPECT_LE(s.drag_load_n, 0.2 * w.standing_load_n + 1e-9);
        }
      }
    for (const auto& wp : p.warps)
      if (wp.hesitation) {
        ++freezes;
        EXPECT_GE(wp.sway_share, 0.6);  // one foot nearly unloads in turn
        EXPECT_GE(wp.sway_period_s, 0.7);
      }
    for (const auto& wp : plain.warps) {
      if (!wp.hesitation) continue;
      EXPECT_LE(wp.sway_share, 0.3);  // the plain hesitation: a small weight shift
    }
  }
  EXPECT_EQ(turns, 20 * 3);
  // 6-10 steps per turn (both feet's turn stances), against 3-5 without the setting.
  EXPECT_GE(turn_stances, turns * 5);
  EXPECT_GE(short_swings, turn_stances * 8 / 10) << "very short swings in turns";
  EXPECT_GE(slides, turn_stances / 2);
  EXPECT_LT(turn_stance_load / turn_stances, 0.9 * straight_stance_load / straight_stances) << "lighter turn stances";
  EXPECT_GE(freezes, 1);
}

TEST(sim_walk_plan, a_shuffled_turn_trial_is_walking_throughout_with_a_sliding_foot_in_its_turns) {
  core::trial_params tp;
  tp.distance_m = 20;
  tp.turn_every_m = 5;
  // Samples with one foot carrying the weight while the other slides: 5-20 % of the standing load
  // on at least four of its five sites (not a forefoot drag, not a heel pivot).
  auto sliding_samples = [&](bool shuffled) {
    int n = 0;
    for (auto w : core::make_cohort(core::sim_group::patient, 6, 21, core::patient_type::parkinsonian)) {
      w.shuffled_turns = shuffled;
      const auto rec = core::simulate_trial(w, 1, 21, core::clean_insole(), tp);
      int changes = 0;
      for (std::size_t i = 1; i < rec.samples.size(); ++i) {
        const auto& f = rec.samples[i].force_n;
        changes += rec.samples[i].reference != rec.samples[i - 1].reference;
        const double l = f[0] + f[1] + f[2] + f[3] + f[4], r = f[5] + f[6] + f[7] + f[8] + f[9];
        for (const std::size_t off : {std::size_t{0}, std::size_t{5}}) {
          const double light = off == 0 ? l : r, heavy = off == 0 ? r : l;
          int loaded_sites = 0;
          for (std::size_t k = 0; k < 5; ++k) loaded_sites += f[off + k] > 0.3;
          n += rec.samples[i].reference == core::state::walking && heavy > 35 && light > 2.5 &&
               light < 0.25 * w.standing_load_n && loaded_sites >= 4;
        }
      }
      EXPECT_EQ(changes, 2) << w.subject;  // stand, walk (turns and freezing included), stand
    }
    return n;
  };
  const int plain = sliding_samples(false), shuffled = sliding_samples(true);
  EXPECT_GE(shuffled, 3 * plain + 100) << "plain " << plain;
}
