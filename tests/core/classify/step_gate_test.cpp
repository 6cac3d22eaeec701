// The post-filter's step gate (core/classify/step_gate.hpp), alone, as the last stage of the run
// bridge (run_bridge.hpp), and in the daemon's pipeline with the off-feet rule's step events.
#include "core/classify/step_gate.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <random>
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

// The gate alone, with the stages' push(state, step): each sample noted as its decision comes.
struct gate_stage {
  step_gate g;
  void push(state s, std::uint8_t step) {
    g.note(step);
    g.push(s);
  }
  bool ready() const { return g.ready(); }
  state pop() { return g.pop(); }
  void finish() { g.finish(); }
};

released gate(std::size_t back, std::size_t ahead, const input& in) {
  gate_stage g{step_gate(back, ahead)};
  return run(g, in);
}

// The rule written offline: walking at i stays walking iff a step lies in [i - back, i + ahead].
std::vector<state> offline(std::size_t back, std::size_t ahead, const input& in) {
  std::vector<state> out = in.states;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (out[i] != W) continue;
    bool stepped = false;
    for (std::size_t k = i >= back ? i - back : 0; k <= i + ahead && k < out.size(); ++k)
      stepped = stepped || in.steps[k];
    if (!stepped) out[i] = S;
  }
  return out;
}

}  // namespace

TEST(step_gate, a_walk_with_steps_stays_walking_and_walking_without_a_step_near_it_is_standing) {
  // A walk with a step every 40 samples (60 .. 340), a stand, then "walking" with no step at all
  // (a stand on a light foot): walking while the last step is at most 150 samples back.
  std::vector<std::size_t> at;
  for (std::size_t k = 60; k <= 340; k += 40) at.push_back(k);
  input in = make({{S, 50}, {W, 300}, {S, 50}, {W, 200}, {S, 50}});
  for (std::size_t i = 0; i < at.size(); ++i) in.steps[at[i]] = i % 2 ? step_right : step_left;
  const auto out = gate(150, 50, in);
  EXPECT_EQ(text(out.states), text(states({{S, 50}, {W, 300}, {S, 50}, {W, 91}, {S, 109}, {S, 50}})));
  EXPECT_EQ(out.states, offline(150, 50, in));
}

TEST(step_gate, the_look_ahead_keeps_the_samples_before_a_walks_first_step) {
  // The reference's walk starts before the first foot-off: walking 30 samples before the first
  // step stays walking with a look-ahead of 50, and 60 samples before it only 50 of them do.
  const auto in = make({{S, 100}, {W, 200}, {S, 100}}, {160, 200, 240, 280});
  EXPECT_EQ(gate(150, 50, in).states, states({{S, 100}, {S, 10}, {W, 190}, {S, 100}}));
  const auto late = make({{S, 100}, {W, 200}, {S, 100}}, {130, 170, 210, 250, 290});
  EXPECT_EQ(gate(150, 50, late).states, states({{S, 100}, {W, 200}, {S, 100}}));
}

TEST(step_gate, standing_and_off_feet_pass_unchanged) {
  const auto in = make({{S, 40}, {O, 40}, {S, 40}, {O, 40}}, {10, 50, 90});
  EXPECT_EQ(gate(20, 5, in).states, in.states);
}

TEST(step_gate, alone_every_decision_waits_the_look_ahead_and_finish_releases_the_rest) {
  const auto in = make({{W, 100}, {S, 50}}, {20, 60});
  const auto out = gate(30, 10, in);
  ASSERT_EQ(out.states.size(), in.states.size());
  for (std::size_t k = 0; k + 10 < in.states.size(); ++k) EXPECT_EQ(out.pushed_at[k], k + 11) << k;
  for (std::size_t k = in.states.size() - 10; k < in.states.size(); ++k)
    EXPECT_EQ(out.pushed_at[k], in.states.size()) << k;  // released by finish()
  EXPECT_EQ(step_gate(30, 10).lag_samples(), 10u);
}

TEST(step_gate, off_changes_nothing_and_holds_nothing) {
  const auto in = make({{W, 30}, {S, 30}, {W, 30}}, {});
  const auto out = gate(0, 0, in);
  EXPECT_EQ(out.states, in.states);
  for (std::size_t k = 0; k < in.states.size(); ++k) EXPECT_EQ(out.pushed_at[k], k + 1) << k;
  EXPECT_EQ(step_gate().lag_samples(), 0u);
}

TEST(step_gate, finish_starts_a_new_stream_whose_steps_are_its_own) {
  // A step at the end of the first stream does not keep the second stream's walking.
  step_gate g(50, 10);
  gate_stage s{g};
  const auto first = run(s, make({{W, 20}}, {5}));
  EXPECT_EQ(first.states, states({{W, 20}}));
  const auto second = run(s, make({{W, 20}}));
  EXPECT_EQ(second.states, states({{S, 20}}));
}

TEST(step_gate, streaming_agrees_with_the_rule_written_offline) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    input in;
    const std::size_t n = 50 + rng() % 400;
    state s = S;
    for (std::size_t i = 0; i < n; ++i) {
      if (rng() % 25 == 0) s = std::array{S, W, O}[rng() % 3];
      in.states.push_back(s);
      in.steps.push_back(rng() % 60 == 0 ? step_left : 0);
    }
    const std::size_t back = rng() % 80, ahead = rng() % 40;
    ASSERT_EQ(gate(back, ahead, in).states, offline(back, ahead, in))
        << "trial " << trial << " back " << back << " ahead " << ahead << "\n"
        << text(in.states) << "\n"
        << text(in.steps);
  }
}

TEST(step_gate, in_the_run_bridge_it_holds_nothing_back_where_the_lag_covers_the_look_ahead) {
  const auto in = make({{S, 100}, {W, 300}, {S, 100}, {W, 200}, {S, 100}}, {120, 160, 200, 240, 280, 320, 360});
  run_bridge covered(60, 10, 0, 0, 150, 50);
  EXPECT_EQ(covered.lag_samples(), 69u);
  const auto out = run(covered, in);
  ASSERT_EQ(out.states.size(), in.states.size());
  for (std::size_t k = 0; k + 69 < in.states.size(); ++k) EXPECT_EQ(out.pushed_at[k], k + 70) << k;
  // The stepless second walk is standing from 150 samples after the last step on (and the bridge
  // left the runs as they were: all are longer than it).
  EXPECT_EQ(out.states, states({{S, 100}, {W, 300}, {S, 100}, {W, 11}, {S, 189}, {S, 100}}));
  // A short bridge: the look-ahead sets the lag.
  EXPECT_EQ(run_bridge(5, 2, 0, 0, 150, 50).lag_samples(), 50u);
}

TEST(step_gate, the_pipeline_keeps_a_stand_on_a_light_foot_standing) {
  // After a walk, a stand with the right foot carrying 8 N (a hemiparetic stand): below TAM's
  // threshold (10 N), so TAM calls it walking, seconds at a time; but the foot is never lifted and
  // put down again (8 N is between the step detector's 8 % and 15 % of the 70 N load), so the
  // gate makes it standing from 1.5 s after the walk's last step on. The walk keeps its times.
  model m = tam_stepping_model();
  auto rec = test::synthetic_gait(test::gait_shape{.stand_s = 3, .walk_s = 8});
  const std::size_t walk_end = 1100, light_from = rec.samples.size();
  for (std::size_t i = 0; i < 500; ++i) {
    core::recorded_sample x = rec.samples[100];  // a quiet standing sample
    x.t_s = static_cast<double>(light_from + i) / 100.0;
    for (std::size_t k = 0; k < 5; ++k) {
      x.force_n[5 + k] = 8.0 / 5;
      x.force_n[k] = 62.0 / 5;
    }
    rec.samples.push_back(x);
  }
  const auto classify = [&](std::size_t back, std::size_t ahead) {
    post_filter_params p;
    p.min_duration_samples = 30;
    p.step_gate_back_samples = back;
    p.step_gate_ahead_samples = ahead;
    m.tam_filter = p;
    sample_pipeline pipe(calibration{}, make_sensor_geometry(1.70), 100, m.factors,
                         make_classifier(m, classifier_method::tam, true), m.tam, bridge_of(p));
    std::vector<state> out;
    for (const auto& x : rec.samples)
      for (const auto& s : pipe.push_forces(x.force_n, x.t_s, false)) out.push_back(s.sample.st);
    for (const auto& s : pipe.finish()) out.push_back(s.sample.st);
    return out;
  };
  const auto plain = classify(0, 0);
  const auto gated = classify(150, 50);
  ASSERT_EQ(plain.size(), rec.samples.size());
  ASSERT_EQ(gated.size(), rec.samples.size());
  std::size_t light_walking_plain = 0, light_walking_gated = 0, walk_changed = 0;
  for (std::size_t k = light_from; k < rec.samples.size(); ++k) {
    light_walking_plain += plain[k] == W;
    light_walking_gated += gated[k] == W;
  }
  for (std::size_t k = 300; k < walk_end; ++k) walk_changed += plain[k] != gated[k];
  EXPECT_GT(light_walking_plain, 400u);  // TAM: the light foot is in swing
  EXPECT_LE(light_walking_gated, 150u);  // at most the look-back after the last step
  EXPECT_EQ(walk_changed, 0u);           // every stride of the walk has steps
}
