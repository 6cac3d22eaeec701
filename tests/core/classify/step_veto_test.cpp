// The post-filter's step veto (core/classify/step_veto.hpp), alone, as the last stage of the run
// bridge (run_bridge.hpp), and in the daemon's pipeline with the off-feet rule's step events.
#include "core/classify/step_veto.hpp"

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/classify/make_classifier.hpp"
#include "core/classify/run_bridge.hpp"
#include "core/classify/sample_pipeline.hpp"
#include "core/insole/sensor_layout.hpp"
#include "tests/core/classify/decision_runs.hpp"
#include "tests/support/synthetic_gait.hpp"

using namespace insoled;
using namespace insoled::core;

namespace {

using namespace insoled::test;

released veto(std::size_t max_n, const input& in, std::size_t confirm = 1) {
  step_veto v(max_n, confirm);
  return run(v, in);
}

// The rule written offline: a pause starts at a standing decision after walking that held a
// step (since the last pause or the last other decision) and runs on over standing and over
// walking runs shorter than `confirm`; one that is at most max_n long (counted to its last
// standing decision) and ends in walking of at least `confirm`, with a step in it, is walking
// from its first step on. One that grows past max_n (at a standing decision j) with at least 3
// steps in it, the last at most max_n / 4 before j, is walking from its first step to its last,
// and a new pause starts after that last step, walking from its start if it ends in walking.
// The steps must be of both feet.
std::vector<state> offline(std::size_t max_n, const input& in, std::size_t confirm = 1) {
  std::vector<state> out = in.states;
  const std::size_t n = in.states.size();
  confirm = std::max<std::size_t>(confirm, 1);
  bool walk_stepped = false;
  std::size_t i = 0;
  while (i < n) {
    if (in.states[i] == W) {
      walk_stepped = walk_stepped || in.steps[i];
      ++i;
      continue;
    }
    if (in.states[i] != S || i == 0 || in.states[i - 1] != W || !walk_stepped) {
      walk_stepped = false;
      ++i;
      continue;
    }
    std::size_t j = i;
    bool confirmed = false, held_from_start = false;
    while (j < n && in.states[j] != O) {
      if (in.states[j] == W) {
        std::size_t e = j;
        while (e < n && in.states[e] == W) ++e;
        if (e - j >= confirm) {
          confirmed = true;
          break;
        }
        j = e;
        continue;
      }
      if (j - i + 1 > max_n) {
        std::size_t steps = 0, first = 0, last = 0;
        std::uint8_t feet = 0;
        for (std::size_t k = i; k <= j; ++k)
          if (in.steps[k]) {
            if (steps++ == 0) first = k;
            last = k;
            feet |= in.steps[k];
          }
        if (steps < 3 || feet != (step_left | step_right) || j - last > max_n / 4) break;
        for (std::size_t m = held_from_start ? i : first; m <= last; ++m) out[m] = W;
        i = last + 1;  // a new pause, held from its start
        held_from_start = i <= j;
      }
      ++j;
    }
    for (std::size_t k = i; confirmed && k < j; ++k)
      if (held_from_start || in.steps[k]) {
        for (std::size_t m = k; m < j; ++m) out[m] = W;
        break;
      }
    walk_stepped = false;
    i = j;
  }
  return out;
}

}  // namespace

TEST(step_veto, a_short_standing_run_with_a_step_between_two_walks_is_walking_from_the_step_on) {
  const auto in = make({{W, 10}, {S, 8}, {W, 10}}, {3, 13});
  const auto out = veto(20, in);
  EXPECT_EQ(out.states, states({{W, 10}, {S, 3}, {W, 15}}));
  // Before the step: released at once; from it on: held until walking comes back (sample 18).
  for (std::size_t k = 0; k < 13; ++k) EXPECT_EQ(out.pushed_at[k], k + 1) << k;
  for (std::size_t k = 13; k < 18; ++k) EXPECT_EQ(out.pushed_at[k], 19u) << k;
}

TEST(step_veto, a_run_without_a_step_stays_standing_and_is_not_held) {
  const auto in = make({{W, 10}, {S, 8}, {W, 10}}, {3, 22});  // steps in the walks only
  const auto out = veto(20, in);
  EXPECT_EQ(out.states, in.states);
  for (std::size_t k = 0; k < in.states.size(); ++k) EXPECT_EQ(out.pushed_at[k], k + 1) << k;
}

TEST(step_veto, a_run_longer_than_the_limit_stays_standing_and_waits_at_most_the_limit) {
  // 21 standing samples with a step at the first: a stop, not a pause.
  const auto in = make({{W, 10}, {S, 21}, {W, 10}}, {3, 10});
  const auto out = veto(20, in);
  EXPECT_EQ(out.states, in.states);
  // Held from the step until the run grew past 20 (its 21st sample, input 31), then released.
  for (std::size_t k = 10; k < 31; ++k) EXPECT_EQ(out.pushed_at[k], 31u) << k;
  for (std::size_t k = 31; k < in.states.size(); ++k) EXPECT_EQ(out.pushed_at[k], k + 1) << k;
  // Exactly at the limit it is a pause.
  EXPECT_EQ(veto(20, make({{W, 10}, {S, 20}, {W, 10}}, {3, 10})).states, states({{W, 40}}));
}

TEST(step_veto, a_pause_still_stepping_at_the_limit_is_walking_to_its_last_step_and_the_steps_may_go_on) {
  // Stepping in place that the classifier calls standing for 40 samples and the walk never comes
  // back: steps every 5 samples from the pause's 3rd sample to its 38th. At the limit (sample 21
  // of the pause) the last step is 3 samples back: walking from the first step (3) to it (18);
  // then a new pause, held, walking again to its last step (38) when it too reaches the limit.
  const auto in = make({{W, 10}, {S, 60}}, {3, 12, 17, 22, 27, 32, 37, 42, 47});
  const auto out = veto(20, in);
  EXPECT_EQ(out.states, states({{W, 10}, {S, 2}, {W, 36}, {S, 22}}));
  EXPECT_EQ(out.states, offline(20, in));
  for (std::size_t k = 0; k < out.pushed_at.size(); ++k)
    EXPECT_LE(out.pushed_at[k], k + 1 + step_veto(20).max_hold_samples()) << k;
  // A stop: two steps (the trailing foot set down) and then still; released as it was.
  const auto stop = make({{W, 10}, {S, 40}}, {3, 12, 16});
  EXPECT_EQ(veto(20, stop).states, stop.states);
  // Three steps, but the last more than a quarter of the limit before it: a stop as well.
  const auto still = make({{W, 10}, {S, 40}}, {3, 11, 13, 15});
  EXPECT_EQ(veto(20, still).states, still.states);
  // Steps of one foot only (a stand on the other, the light foot's load about the thresholds).
  const auto one_foot = make({{W, 10}, {S, 60}}, {3, 12, 17, 22, 27, 32, 37, 42, 47}, step_left);
  EXPECT_EQ(veto(20, one_foot).states, one_foot.states);
}

TEST(step_veto, only_where_the_walking_after_the_pause_holds_for_the_confirmation) {
  // The end of a walk: standing from the last step on, a weight shift read as walking for 2
  // samples, standing for good: the stop stays where it was.
  const auto end = make({{W, 10}, {S, 8}, {W, 2}, {S, 30}}, {3, 12});
  EXPECT_EQ(veto(20, end, 3).states, end.states);
  // The same pause inside a walk that goes on is walking from the step; the walking that
  // confirms it waits with it.
  const auto out = veto(20, make({{W, 10}, {S, 8}, {W, 10}}, {3, 12}), 3);
  EXPECT_EQ(out.states, states({{W, 10}, {S, 2}, {W, 16}}));
  for (std::size_t k = 12; k < 21; ++k) EXPECT_EQ(out.pushed_at[k], 21u) << k;
  EXPECT_EQ(step_veto(20, 3).max_hold_samples(), 23u);
  // Walking shorter than the confirmation inside a pause is part of it.
  EXPECT_EQ(veto(20, make({{W, 10}, {S, 4}, {W, 2}, {S, 4}, {W, 10}}, {3, 11}), 3).states,
            states({{W, 10}, {S, 1}, {W, 19}}));
}

TEST(step_veto, only_between_two_walks) {
  // The first run, a run after off feet, a run before off feet, a run the end leaves open, and a
  // run after walking without a step (a foot put down at the start of a stream).
  for (const auto& in : {make({{S, 5}, {W, 10}}, {2}), make({{O, 5}, {S, 5}, {W, 10}}, {7}),
                         make({{W, 10}, {S, 5}, {O, 5}}, {3, 11}), make({{W, 10}, {S, 5}}, {3, 11}),
                         make({{W, 10}, {S, 5}, {W, 10}}, {11})})  // the last: no step in the walk before
    EXPECT_EQ(veto(20, in).states, in.states);
}

TEST(step_veto, off_changes_nothing_and_holds_nothing) {
  const auto in = make({{W, 10}, {S, 8}, {W, 10}, {S, 3}, {O, 4}}, {3, 12, 14, 29});
  const auto out = veto(0, in);
  EXPECT_EQ(out.states, in.states);
  for (std::size_t k = 0; k < in.states.size(); ++k) EXPECT_EQ(out.pushed_at[k], k + 1) << k;
  // The same for the run bridge without a veto: the steps are ignored.
  run_bridge b(6, 2, 0, 0);
  run_bridge plain(6, 2);
  input no_steps = in;
  no_steps.steps.assign(in.steps.size(), 0);
  EXPECT_EQ(run(b, in).states, run(plain, no_steps).states);
}

TEST(step_veto, finish_releases_a_held_run_as_standing_and_starts_a_new_stream) {
  step_veto v(20);
  for (state s : states({{W, 5}, {S, 4}})) v.push(s, step_left);
  std::vector<state> out;
  while (v.ready()) out.push_back(v.pop());
  EXPECT_EQ(out.size(), 5u);  // the standing run is held from its step (its first sample) on
  EXPECT_EQ(v.pending(), 4u);
  v.finish();
  while (v.ready()) out.push_back(v.pop());
  EXPECT_EQ(out, states({{W, 5}, {S, 4}}));
  // The next stream's first run has no walk before it.
  for (state s : states({{S, 3}, {W, 2}})) v.push(s, step_left);
  EXPECT_EQ(v.pending(), 5u);
  out.clear();
  while (v.ready()) out.push_back(v.pop());
  EXPECT_EQ(out, states({{S, 3}, {W, 2}}));
}

TEST(step_veto, streaming_agrees_with_the_rule_written_offline) {
  std::mt19937 gen(11);
  std::discrete_distribution<int> pick({6, 6, 1});
  std::uniform_int_distribution<int> length(1, 30);
  std::bernoulli_distribution rare_step(0.05), frequent_step(0.2);  // the latter: stepping at the limit
  std::uniform_int_distribution<int> foot(1, 3);
  for (int trial = 0; trial < 300; ++trial) {
    auto& step = trial % 2 ? rare_step : frequent_step;
    input in;
    while (in.states.size() < 300)
      in.states.insert(in.states.end(), static_cast<std::size_t>(length(gen)), static_cast<state>(pick(gen)));
    for (std::size_t k = 0; k < in.states.size(); ++k)
      in.steps.push_back(step(gen) ? static_cast<std::uint8_t>(foot(gen)) : std::uint8_t{0});
    const std::size_t max_n = static_cast<std::size_t>(trial % 25);
    const std::size_t confirm = static_cast<std::size_t>(trial % 7);
    const auto out = veto(max_n, in, confirm);
    ASSERT_EQ(text(out.states), text(max_n == 0 ? in.states : offline(max_n, in, confirm)))
        << "trial " << trial << ", max " << max_n << ", confirm " << confirm << "\ninput " << text(in.states)
        << "\nsteps " << text(in.steps);
    const std::size_t hold = step_veto(max_n, confirm).max_hold_samples();
    for (std::size_t k = 0; k < out.pushed_at.size(); ++k)
      ASSERT_LE(out.pushed_at[k], k + 1 + hold) << "trial " << trial << ": held longer than the limit";
  }
}

TEST(step_veto, in_the_run_bridge_it_acts_on_the_bridged_decisions_and_keeps_the_usual_lag) {
  // A 3-sample pause is bridged (bridge 5), a 12-sample one with a step is vetoed (limit 20), a
  // 12-sample one without a step stays, and so does the final stop.
  const auto in = make({{S, 20}, {W, 20}, {S, 3}, {W, 20}, {S, 12}, {W, 20}, {S, 12}, {W, 20}, {S, 30}}, {30, 65, 80});
  run_bridge b(5, 2, 0, 20);
  EXPECT_EQ(b.lag_samples(), 6u);
  EXPECT_EQ(b.max_hold_samples(), 22u);  // 20 + the confirmation
  const auto out = run(b, in);
  EXPECT_EQ(out.states, states({{S, 20}, {W, 43}, {S, 2}, {W, 30}, {S, 12}, {W, 20}, {S, 30}}));
  // Everything outside the vetoed run comes out at the bridge's lag.
  for (std::size_t k = 0; k + 6 < in.states.size(); ++k) {
    if (k >= 65 && k <= 75) continue;  // held; 75 waits for the confirmation with them
    EXPECT_EQ(out.pushed_at[k], k + 7) << k;
  }
}

TEST(step_veto, the_pipeline_turns_tams_double_supports_into_walking_with_the_off_feet_rules_steps) {
  // TAM calls every double support standing, and each begins with a heel strike: a step of the
  // off-feet rule. The final stop (3 s) is longer than the veto and keeps its times.
  model m = tam_stepping_model();
  const auto rec = test::synthetic_gait(test::gait_shape{.stand_s = 3, .walk_s = 8});
  const auto classify = [&](std::size_t veto_samples) {
    post_filter_params p;
    p.step_veto_samples = veto_samples;
    m.tam_filter = p;
    sample_pipeline pipe(calibration{}, make_sensor_geometry(1.70), 100, m.factors,
                         make_classifier(m, classifier_method::tam, true), m.tam, bridge_of(p));
    std::vector<pipeline_sample> out;
    std::size_t held_most = 0;
    for (std::size_t i = 0; i < rec.samples.size(); ++i) {
      for (const auto& s : pipe.push_forces(rec.samples[i].force_n, rec.samples[i].t_s, false)) out.push_back(s);
      held_most = std::max(held_most, i + 1 - out.size());
    }
    for (const auto& s : pipe.finish()) out.push_back(s);
    EXPECT_LE(held_most, veto_samples);
    return out;
  };
  const auto plain = classify(0);
  const auto vetoed = classify(200);
  ASSERT_EQ(plain.size(), rec.samples.size());
  ASSERT_EQ(vetoed.size(), rec.samples.size());
  std::size_t walk_standing_plain = 0, walk_standing_vetoed = 0, changed_outside = 0;
  std::size_t last_walking_plain = 0, last_walking_vetoed = 0;
  for (std::size_t k = 0; k < rec.samples.size(); ++k) {
    ASSERT_EQ(vetoed[k].sample.t_s, rec.samples[k].t_s) << k;
    const bool in_walk = rec.samples[k].reference == W;
    if (in_walk) {
      walk_standing_plain += plain[k].sample.st == S;
      walk_standing_vetoed += vetoed[k].sample.st == S;
    } else if (plain[k].sample.st != vetoed[k].sample.st) {
      ++changed_outside;
    }
    if (plain[k].sample.st == W) last_walking_plain = k;
    if (vetoed[k].sample.st == W) last_walking_vetoed = k;
  }
  EXPECT_GT(walk_standing_plain, 100u) << "TAM's double supports: the test does not test the veto";
  EXPECT_LT(walk_standing_vetoed, walk_standing_plain / 10);
  EXPECT_EQ(changed_outside, 0u);
  EXPECT_EQ(last_walking_vetoed, last_walking_plain);  // the stop is not moved
}
