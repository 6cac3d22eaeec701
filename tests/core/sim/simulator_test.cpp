// The simulator as a sample source: determinism, the measurement chain, the noisy insole, a day.
#include <map>

#include <gtest/gtest.h>

#include "core/sim/sim_day.hpp"
#include "core/sim/sim_episodes.hpp"
#include "core/sim/sim_source.hpp"
#include "tests/core/sim/simulator_fixture.hpp"

using namespace insoled;

TEST(simulator, same_seed_same_samples_other_seed_other_samples) {
  const auto w = core::make_cohort(core::sim_group::patient, 1, 7).front();
  auto a = core::make_trial_simulator(w, 1, 7), b = core::make_trial_simulator(w, 1, 7);
  auto c = core::make_trial_simulator(w, 2, 7);
  bool differs = false;
  while (!a.done()) {
    ASSERT_FALSE(b.done());
    const auto sa = a.next();
    const auto& sb = b.next();
    EXPECT_EQ(sa.adc, sb.adc);
    EXPECT_EQ(sa.state, sb.state);
    if (!c.done()) differs |= c.next().adc != sa.adc;
  }
  EXPECT_TRUE(b.done());
  EXPECT_TRUE(differs);
}

TEST(simulator, forces_are_the_adc_counts_read_back) {
  // PROTOCOL.md section 4: the recording holds what the counts read back as, so quantisation is real.
  const auto w = core::make_cohort(core::sim_group::healthy, 1, 3).front();
  auto sim = core::make_trial_simulator(w, 1, 3);
  core::calibration cal;
  while (!sim.done()) {
    const auto& s = sim.next();
    for (std::size_t i = 0; i < core::sensor_count; ++i) {
      ASSERT_LE(s.adc[i], 4094);
      ASSERT_EQ(s.force_n[i], cal.to_newtons(i, s.adc[i]));
    }
  }
}

TEST(simulator, noisy_insole_lifts_standing_cop_w_like_the_real_moticon_insole) {
  // ../shared/data/real/moticon: quiet-standing COP_W median about 1600 deg/s (METHOD.md
  // section 1); the clean setting stays near the paper's 38 deg/s.
  auto median_standing = [](const core::measurement_params& m) {
    std::vector<double> v;
    for (const auto& d : test::simulate_cohort(core::sim_group::healthy, 3, 2, m))
      for (std::size_t i = 0; i < d.samples.size(); ++i)
        if (d.samples[i].state == 0) v.push_back(d.factors[i].cop_w_deg_s);
    return test::quantile(v, 0.5);
  };
  EXPECT_LT(median_standing(core::clean_insole()), 100);
  const double noisy = median_standing(core::noisy_insole());
  EXPECT_GT(noisy, 800);
  EXPECT_LT(noisy, 3000);
}

TEST(simulator, an_hour_at_home_has_every_state_and_consistent_episodes) {
  core::seeded_rng rng(5);
  const auto w = core::make_wearer(core::sim_group::healthy, "H01", rng);
  core::simulator sim(w, core::make_day_source(w), core::clean_insole(), 5, 100, 360000);
  core::episode_tracker tracker(100);
  std::vector<core::sim_episode> episodes;
  std::map<int, std::size_t> samples;
  int steps = 0;
  std::size_t n = 0;
  while (!sim.done()) {
    const auto& s = sim.next();
    ++samples[s.state];
    steps += s.heel_strikes;
    ++n;
    if (auto e = tracker.push(s)) episodes.push_back(*e);
  }
  if (auto e = tracker.finish()) episodes.push_back(*e);
  EXPECT_EQ(n, 360000u);
  ASSERT_EQ(samples.size(), 3u);
  EXPECT_GT(samples[2], n / 2);  // mostly off feet
  EXPECT_GT(samples[1], n / 100);
  double covered = 0;
  int episode_steps = 0;
  std::vector<double> bout_steps;
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    covered += episodes[i].end_s - episodes[i].start_s;
    if (i > 0) {
      EXPECT_DOUBLE_EQ(episodes[i].start_s, episodes[i - 1].end_s);
    }
    episode_steps += episodes[i].steps;
    if (episodes[i].state == 1) bout_steps.push_back(episodes[i].steps);
  }
  EXPECT_NEAR(covered, 3600, 1e-6);
  EXPECT_EQ(episode_steps, steps);
  // Many short bouts, few long: the median is well below the mean.
  ASSERT_GT(bout_steps.size(), 5u);
  double mean = 0;
  for (double b : bout_steps) mean += b / static_cast<double>(bout_steps.size());
  EXPECT_LT(test::quantile(bout_steps, 0.5), mean);
}

TEST(simulator, off_feet_load_is_far_below_standing) {
  core::seeded_rng rng(9);
  const auto w = core::make_wearer(core::sim_group::patient, "P01", rng);
  core::simulator sim(w, core::make_day_source(w), core::clean_insole(), 9, 100, 200000);
  while (!sim.done()) {
    const auto& s = sim.next();
    double sum = 0;
    for (double f : s.force_n) sum += f;
    // Standing up and sitting down switch state at the halfway load; the spells themselves
    // carry a small residual load (sitting) or next to none.
    const bool spell = s.activity == core::activity_kind::sit || s.activity == core::activity_kind::lie ||
                       s.activity == core::activity_kind::not_worn;
    if (spell) {
      ASSERT_EQ(s.state, 2);
      ASSERT_LT(sum, 0.3 * w.standing_load_n);
    }
  }
}

TEST(simulator, simulated_insole_is_an_endless_deterministic_byte_source) {
  core::sim_source_params p;
  p.scenario = core::sim_scenario::trials;
  p.group = core::sim_group::patient;
  core::simulated_insole a(p), b(p);
  std::size_t walking = 0, trials_started = 0;
  std::int8_t previous = 0;
  for (int i = 0; i < 100 * 120; ++i) {  // two minutes: several trials back to back
    ASSERT_FALSE(a.done());
    const std::string bytes = a.next_bytes();
    ASSERT_EQ(bytes, b.next_bytes());
    ASSERT_EQ(bytes.size(), 32u);
    walking += a.sample().state == 1;
    trials_started += previous == 0 && a.sample().state == 1;
    previous = a.sample().state;
  }
  EXPECT_GT(trials_started, 2u);
  EXPECT_GT(walking, 100u * 20);
  p.hours = 0.001;
  core::simulated_insole limited(p);
  int n = 0;
  while (!limited.done()) {
    limited.next_bytes();
    ++n;
  }
  EXPECT_EQ(n, 360);
}
