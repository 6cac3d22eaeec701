// Realism of the paper's trials (section 2.3) on seeded cohorts: the numbers docs/simulator.md
// quotes, checked against the paper (Tables 2 and 3) and the real recordings of ../shared/data/real.
#include <cmath>
#include <numeric>

#include <gtest/gtest.h>

#include "tests/core/sim/simulator_fixture.hpp"

using namespace insoled;
using namespace insoled::test;

namespace {

const std::vector<sim_trial_data>& healthy() {
  static const auto d = simulate_cohort(core::sim_group::healthy, 8, 4);
  return d;
}
const std::vector<sim_trial_data>& patients() {
  static const auto d = simulate_cohort(core::sim_group::patient, 4, 8);
  return d;
}

double mean(const std::vector<double>& v) {
  return v.empty() ? 0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

struct walk_numbers {
  std::vector<double> speed_mps, cadence_steps_min;
};

walk_numbers walking(const std::vector<sim_trial_data>& data) {
  walk_numbers out;
  for (const auto& d : data) {
    int walking_samples = 0, steps = 0;
    for (const auto& s : d.samples) {
      walking_samples += s.state == 1;
      steps += s.state == 1 ? s.heel_strikes : 0;
    }
    const double t = walking_samples / 100.0;
    out.speed_mps.push_back(5.0 / t);
    out.cadence_steps_min.push_back(60.0 * steps / t);
  }
  return out;
}

// COP_W of the standing and of the walking samples.
std::pair<std::vector<double>, std::vector<double>> cop_w_by_state(const std::vector<sim_trial_data>& data) {
  std::vector<double> st, wk;
  for (const auto& d : data)
    for (std::size_t i = 0; i < d.samples.size(); ++i)
      (d.samples[i].state == 0 ? st : wk).push_back(d.factors[i].cop_w_deg_s);
  return {st, wk};
}

// TAM without a post-filter (eq. 14): walking when either foot is below GRF_TH.
double tam_walking_accuracy(const std::vector<sim_trial_data>& data) {
  const double th = tam_threshold_n(data);
  int ok = 0, n = 0;
  for (const auto& d : data)
    for (std::size_t i = 0; i < d.samples.size(); ++i)
      if (d.samples[i].state == 1) {
        ++n;
        ok += d.factors[i].grf_l_n < th || d.factors[i].grf_r_n < th;
      }
  return 100.0 * ok / n;
}

}  // namespace

TEST(simulator_trial, labels_stand_walk_stand_in_that_order) {
  for (const auto& d : healthy()) {
    int changes = 0;
    for (std::size_t i = 1; i < d.samples.size(); ++i) changes += d.samples[i].state != d.samples[i - 1].state;
    EXPECT_EQ(changes, 2);
    EXPECT_EQ(d.samples.front().state, 0);
    EXPECT_EQ(d.samples.back().state, 0);
  }
}

TEST(simulator_trial, standing_sums_are_fsr_level_not_body_weight) {
  // PROTOCOL.md section 4: 50-100 N; paper Table 2: standing modes 70 N healthy, 80 N patients.
  for (const auto* data : {&healthy(), &patients()}) {
    std::vector<double> sums;
    for (const auto& d : *data)
      for (std::size_t i = 0; i < d.samples.size(); ++i)
        if (d.samples[i].state == 0) sums.push_back(d.factors[i].grf_n);
    EXPECT_GT(quantile(sums, 0.05), 40.0);
    EXPECT_LT(quantile(sums, 0.95), 110.0);
  }
  std::vector<double> h, p;
  for (const auto& d : healthy()) h.push_back(d.wearer.standing_load_n);
  for (const auto& d : patients()) p.push_back(d.wearer.standing_load_n);
  EXPECT_NEAR(mean(h), 70, 8);
  EXPECT_NEAR(mean(p), 80, 10);
}

TEST(simulator_trial, swing_foot_is_unloaded_for_healthy_and_dragged_by_shufflers) {
  // Paper Fig. 7 and Table 2: swing-foot GRF mode near 0; 96 % (healthy) and 89.5 % (patients)
  // of swing-foot samples below GRF_TH.
  auto swing_sums = [](const std::vector<sim_trial_data>& data) {
    std::vector<double> v;
    for (const auto& d : data)
      for (std::size_t i = 0; i < d.samples.size(); ++i)
        for (int f = 0; f < 2; ++f)
          if (d.samples[i].state == 1 && d.samples[i].swing[f])
            v.push_back(f == 0 ? d.factors[i].grf_l_n : d.factors[i].grf_r_n);
    return v;
  };
  const auto h = swing_sums(healthy()), p = swing_sums(patients());
  const double th_h = tam_threshold_n(healthy()), th_p = tam_threshold_n(patients());
  auto below = [](const std::vector<double>& v, double th) {
    return 100.0 * static_cast<double>(std::count_if(v.begin(), v.end(), [th](double x) { return x < th; })) /
           static_cast<double>(v.size());
  };
  EXPECT_LT(quantile(h, 0.5), 0.5);
  EXPECT_GT(below(h, th_h), 95.0);
  EXPECT_GT(mean(p), 2.0);
  EXPECT_LT(below(p, th_p), 95.0);
  EXPECT_GT(below(p, th_p), 75.0);
}

TEST(simulator_trial, speeds_and_cadences_are_the_papers) {
  // Table 3: 0.83 (0.08) m/s healthy, 0.29 (0.06) m/s patients.
  const auto h = walking(healthy()), p = walking(patients());
  EXPECT_NEAR(mean(h.speed_mps), 0.83, 0.12);
  EXPECT_NEAR(mean(p.speed_mps), 0.29, 0.08);
  EXPECT_GT(mean(h.cadence_steps_min), 85);
  EXPECT_LT(mean(h.cadence_steps_min), 120);
  EXPECT_GT(mean(p.cadence_steps_min), 45);
  EXPECT_LT(mean(p.cadence_steps_min), 85);
}

TEST(simulator_trial, stance_rolls_over_from_heel_to_toe) {
  // Onset (20 % of the site's peak) order of the real gaitpdb controls: heel, cuboid, 5th and 1st
  // metatarsal, toe.
  std::array<double, 5> onset_sum{};
  int stances = 0;
  for (const auto& d : healthy()) {
    for (std::size_t f = 0; f < 2; ++f) {
      for (std::size_t i = 1; i + 1 < d.samples.size(); ++i) {
        if (!(d.samples[i - 1].swing[f] && !d.samples[i].swing[f] && d.samples[i].state == 1)) continue;
        std::size_t end = i;
        while (end < d.samples.size() && !d.samples[end].swing[f]) ++end;
        if (end == d.samples.size()) continue;
        for (std::size_t k = 0; k < 5; ++k) {
          double peak = 0;
          for (std::size_t j = i; j < end; ++j) peak = std::max(peak, d.samples[j].true_force_n[5 * f + k]);
          std::size_t j = i;
          while (j < end && d.samples[j].true_force_n[5 * f + k] < 0.2 * peak) ++j;
          onset_sum[k] += static_cast<double>(j - i);
        }
        ++stances;
      }
    }
  }
  ASSERT_GT(stances, 50);
  // Site order toe, met1, met5, mid, heel.
  EXPECT_LT(onset_sum[4], onset_sum[3]);
  EXPECT_LT(onset_sum[3], onset_sum[2]);
  EXPECT_LT(onset_sum[2], onset_sum[1]);
  EXPECT_LT(onset_sum[1], onset_sum[0]);
}

TEST(simulator_trial, cop_w_modes_are_in_the_papers_regimes) {
  // Table 2: standing modes 38-39 deg/s; walking several hundred. The real gaitpdb walking mode
  // is about 225 deg/s; ours is within a factor two of it.
  for (const auto* data : {&healthy(), &patients()}) {
    const auto [st, wk] = cop_w_by_state(*data);
    EXPECT_LT(histogram_mode(st, 0, 2000, 100), 80);
    EXPECT_GT(histogram_mode(wk, 0, 3000, 60), 110);
    EXPECT_GT(quantile(wk, 0.5), 4 * quantile(st, 0.5));
  }
}

TEST(simulator_trial, shuffling_costs_the_tam_walking_accuracy) {
  // Paper Fig. 6: TAM walking accuracy 98.56 % healthy, 87.22 % patients. Without a post-filter
  // double support also counts as standing, so both are lower here; the drop is the point.
  const double h = tam_walking_accuracy(healthy()), p = tam_walking_accuracy(patients());
  EXPECT_GT(h, 75);
  EXPECT_GT(h - p, 7);
}

TEST(simulator_trial, no_method_is_perfect_on_standing) {
  // APAs before the first step and settling after the last make standing COP_W overlap walking
  // (paper section 4): some standing samples must lie above the walking median's fifth.
  for (const auto* data : {&healthy(), &patients()}) {
    const auto [st, wk] = cop_w_by_state(*data);
    const double th = quantile(wk, 0.05);
    const double above = static_cast<double>(std::count_if(st.begin(), st.end(), [th](double x) { return x >= th; }));
    EXPECT_GT(above / static_cast<double>(st.size()), 0.02);
    EXPECT_LT(above / static_cast<double>(st.size()), 0.2);
  }
}

TEST(simulator_trial, the_other_foot_carries_the_body_during_every_swing) {
  // Regression: the first stance of the stance foot once lost its roll-over loads (a stance record
  // built positionally after a new member), so both feet were unloaded during the first swing.
  for (const auto* data : {&healthy(), &patients()}) {
    for (const auto& d : *data) {
      for (const auto& s : d.samples) {
        for (std::size_t f = 0; f < 2; ++f) {
          if (!s.swing[f]) continue;
          double other = 0;
          for (std::size_t k = 0; k < 5; ++k) other += s.true_force_n[5 * (1 - f) + k];
          ASSERT_GT(other, 0.25 * d.wearer.standing_load_n) << d.wearer.subject << " t " << s.t_s;
        }
      }
    }
  }
}
