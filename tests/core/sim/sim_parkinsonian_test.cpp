// The Parkinsonian patient subtype (`--patient-type parkinsonian`) on a seeded cohort, measured
// as scripts/gait_stats.py measures the real gaitpdb-ga patients (GaPt*, ../shared/data/real):
// per-foot contact phases above the recording's TAM threshold (eq. 14, per foot) inside walking.
// The ranges are the real patients' figures (docs/simulator.md, "The Parkinsonian subtype").
#include <algorithm>
#include <cmath>
#include <numeric>

#include <gtest/gtest.h>

#include "tests/core/sim/simulator_fixture.hpp"

using namespace insoled;
using namespace insoled::test;

namespace {

struct gait_numbers {
  std::vector<double> stance_s, swing_s, double_s, stride_cv_pct, walk_sum_n, stand_sum_n, swing_sum_n;
  std::array<std::vector<double>, core::sensors_per_foot> peak_n;
  double cadence_steps_min = 0;
};

double mean(const std::vector<double>& v) {
  return v.empty() ? 0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

double median(std::vector<double> v) { return quantile(std::move(v), 0.5); }

// 6 Parkinsonian patients x 3 walks of 20 m (the real ones walk for minutes; 5 m trials have too
// few strides for the stride-time CV), seed 42, clean insole.
const std::vector<sim_trial_data>& pd_walks() {
  static const auto d = [] {
    std::vector<sim_trial_data> out;
    core::trial_params p;
    p.distance_m = 20;
    for (const auto& w : core::make_cohort(core::sim_group::patient, 6, 42, core::patient_type::parkinsonian))
      for (int k = 1; k <= 3; ++k) {
        sim_trial_data t{w, {}, {}};
        auto sim = core::make_trial_simulator(w, k, 42, core::clean_insole(), p);
        while (!sim.done()) t.samples.push_back(sim.next());
        out.push_back(std::move(t));
      }
    return out;
  }();
  return d;
}

gait_numbers measure(const std::vector<sim_trial_data>& data) {
  gait_numbers g;
  double walking_s = 0;
  int strides = 0;
  for (const auto& d : data) {
    const auto n = d.samples.size();
    auto foot_sum = [&](std::size_t i, std::size_t off) {
      double s = 0;
      for (std::size_t k = 0; k < core::sensors_per_foot; ++k) s += d.samples[i].force_n[off + k];
      return s;
    };
    for (std::size_t i = 0; i < n; ++i) {
      const double sum = foot_sum(i, 0) + foot_sum(i, 5);
      if (d.samples[i].state == 1) {
        g.walk_sum_n.push_back(sum);
        walking_s += 0.01;
      } else if (d.samples[i].state == 0) {
        g.stand_sum_n.push_back(sum);
      }
    }
    std::array<std::vector<bool>, 2> on;
    for (std::size_t side = 0; side < 2; ++side) {
      std::vector<double> sums(n);
      for (std::size_t i = 0; i < n; ++i) sums[i] = foot_sum(i, 5 * side);
      const double lo = *std::min_element(sums.begin(), sums.end());
      const double hi = *std::max_element(sums.begin(), sums.end());
      const double th = lo + 0.10 * (hi - lo);
      on[side].resize(n);
      for (std::size_t i = 0; i < n; ++i) on[side][i] = sums[i] >= th;
    }
    for (std::size_t side = 0; side < 2; ++side) {
      const auto& o = on[side];
      const auto& other = on[1 - side];
      std::vector<std::size_t> edges, starts;
      for (std::size_t i = 1; i < n; ++i)
        if (o[i] != o[i - 1]) edges.push_back(i);
      auto all_walk = [&](std::size_t a, std::size_t b) {
        for (std::size_t j = a; j < b; ++j)
          if (d.samples[j].state != 1) return false;
        return true;
      };
      for (std::size_t e = 0; e + 1 < edges.size(); ++e) {
        const auto a = edges[e], b = edges[e + 1];
        if (o[a]) starts.push_back(a);
        if (!all_walk(a, b)) continue;
        const double dur = static_cast<double>(b - a) / 100.0;
        if (o[a]) {
          g.stance_s.push_back(dur);
          int both = 0;
          for (std::size_t j = a; j < b; ++j) both += other[j];
          g.double_s.push_back(both / 100.0);
          for (std::size_t k = 0; k < core::sensors_per_foot; ++k) {
            double pk = 0;
            for (std::size_t j = a; j < b; ++j) pk = std::max(pk, d.samples[j].force_n[5 * side + k]);
            g.peak_n[k].push_back(pk);
          }
        } else {
          g.swing_s.push_back(dur);
          for (std::size_t j = a; j < b; ++j) g.swing_sum_n.push_back(foot_sum(j, 5 * side));
        }
      }
      std::vector<double> cycles;
      for (std::size_t e = 0; e + 1 < starts.size(); ++e)
        if (all_walk(starts[e], starts[e + 1]) && starts[e + 1] - starts[e] < 400)
          cycles.push_back(static_cast<double>(starts[e + 1] - starts[e]) / 100.0);
      strides += static_cast<int>(cycles.size());
      if (cycles.size() >= 4) {
        const double med = median(cycles);
        std::vector<double> dev;
        for (double c : cycles) dev.push_back(std::abs(c - med));
        g.stride_cv_pct.push_back(100 * 1.4826 * median(dev) / med);
      }
    }
  }
  // Each foot's strides, summed over both feet: one per step.
  g.cadence_steps_min = walking_s > 0 ? 60.0 * strides / walking_s : 0;
  return g;
}

}  // namespace

TEST(sim_parkinsonian, the_default_patient_cohort_is_the_hemiparetic_one) {
  const auto a = core::make_cohort(core::sim_group::patient, 3, 7);
  const auto b = core::make_cohort(core::sim_group::patient, 3, 7, core::patient_type::hemiparetic);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].subject, b[i].subject);
    EXPECT_EQ(a[i].speed_mps, b[i].speed_mps);
    EXPECT_EQ(a[i].kind, core::patient_type::hemiparetic);
    EXPECT_EQ(a[i].unaffected_drag_probability, 0.08);
    EXPECT_EQ(a[i].affected_step_share, 0.54);
  }
}

TEST(sim_parkinsonian, mixed_cohorts_alternate_and_every_cohort_is_deterministic) {
  const auto m = core::make_cohort(core::sim_group::patient, 4, 9, core::patient_type::mixed);
  EXPECT_EQ(m[0].kind, core::patient_type::hemiparetic);
  EXPECT_EQ(m[1].kind, core::patient_type::parkinsonian);
  EXPECT_EQ(m[0].subject, "P01");
  EXPECT_EQ(m[1].subject, "D02");
  const auto again = core::make_cohort(core::sim_group::patient, 4, 9, core::patient_type::mixed);
  for (std::size_t i = 0; i < m.size(); ++i) EXPECT_EQ(m[i].speed_mps, again[i].speed_mps);
  const auto w = core::make_cohort(core::sim_group::patient, 1, 5, core::patient_type::parkinsonian).front();
  const auto r1 = core::simulate_trial(w, 1, 5);
  const auto r2 = core::simulate_trial(w, 1, 5);
  ASSERT_EQ(r1.samples.size(), r2.samples.size());
  for (std::size_t i = 0; i < r1.samples.size(); i += 97) EXPECT_EQ(r1.samples[i].force_n, r2.samples[i].force_n);
  EXPECT_EQ(r1.header.extra.at("patient_type"), "parkinsonian");
}

TEST(sim_parkinsonian, walks_at_a_near_normal_cadence_with_short_slow_steps) {
  for (const auto& w : core::make_cohort(core::sim_group::patient, 20, 3, core::patient_type::parkinsonian)) {
    EXPECT_GE(w.speed_mps, 0.6);
    EXPECT_LE(w.speed_mps, 1.0);
    EXPECT_GE(w.cadence_steps_min(), 90);
    EXPECT_LE(w.cadence_steps_min(), 125);
    EXPECT_GT(w.step_length_m, 0.3);
    EXPECT_LT(w.step_length_m, 0.6);  // at this cadence a healthy step is some 0.7 m
  }
}

// Real gaitpdb-ga patients (gait_stats.py on GaPt*): stance 0.69 +- 0.17 s, swing 0.41 +- 0.09 s,
// double support per stance 0.28 s (median 0.25), cadence 108/min, stride-time CV median 3.8 %
// (p05-p95 2.6-11.6), walking sum 52 N against 62 N standing (0.84), swing-foot sum mean 0.68 N,
// site peaks toe 14, met1 24, met5 16, mid 15, heel 17 N (heel / met1 0.73; controls 1.0).
TEST(sim_parkinsonian, stance_swing_and_loads_match_the_real_gaitpdb_patients) {
  const auto g = measure(pd_walks());
  ASSERT_GT(g.stance_s.size(), 200u);
  EXPECT_NEAR(mean(g.stance_s), 0.69, 0.08);
  EXPECT_NEAR(mean(g.swing_s), 0.41, 0.06);
  EXPECT_NEAR(mean(g.double_s), 0.28, 0.06);
  // Both double supports of a cycle fall in each stance: real 0.28 / 1.11 s = 25 % of the cycle
  // (the hemiparetic simulated patients: 47 %).
  const double ds_share = mean(g.double_s) / (mean(g.stance_s) + mean(g.swing_s));
  EXPECT_GT(ds_share, 0.18);
  EXPECT_LT(ds_share, 0.32);
  EXPECT_NEAR(g.cadence_steps_min, 108, 12);
  const double cv = median(g.stride_cv_pct);
  EXPECT_GE(cv, 2.5);
  EXPECT_LE(cv, 6.5);
  const double walk_to_stand = mean(g.walk_sum_n) / median(g.stand_sum_n);
  EXPECT_GT(walk_to_stand, 0.68);  // real controls 52 / 64 = 0.81
  EXPECT_LT(walk_to_stand, 0.95);
  EXPECT_LT(mean(g.swing_sum_n), 1.5);  // little drag (hemiparetic simulated patients: 1.95 N)
  const double heel = mean(g.peak_n[core::site_heel]), met1 = mean(g.peak_n[core::site_met1]);
  const double toe = mean(g.peak_n[core::site_toe]);
  EXPECT_GT(heel / met1, 0.55);
  EXPECT_LT(heel / met1, 0.9);
  EXPECT_LT(toe / met1, 0.8);  // real 0.58: weak push-off
}
