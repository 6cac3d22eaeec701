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
