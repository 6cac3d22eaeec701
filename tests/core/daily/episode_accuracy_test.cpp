// The builder against a known truth: a two-hour stream of random bouts with a noisy classifier.
// The record's accuracy targets (walking and standing minutes within 5 %, walking bouts within
// 10 %, steps within 5 %) must hold for the cleaning itself, before any classifier error.
#include <cmath>

#include <gtest/gtest.h>

#include "core/daily/episode_builder.hpp"
#include "tests/core/daily/episode_stream.hpp"

using namespace insoled::core;
using insoled::test::build;
using insoled::test::episode_stream;

TEST(episode_accuracy, cleaning_keeps_minutes_bouts_and_steps_of_a_noisy_stream) {
  episode_stream s;
  s.flicker(0.05);
  double truth_s[3] = {0, 0, 0};
  long truth_bouts = 0;
  state last = state::off_feet;
  while (s.samples().size() < 720'000) {
    // The next state differs from the last; walks of 4-120 s, standing 5-120 s, off feet 10-600 s.
    const auto st = static_cast<state>((static_cast<int>(last) + 1 + (s.uniform() < 0.5)) % 3);
    const double len = st == state::walking    ? 4 + 116 * s.uniform()
                       : st == state::standing ? 5 + 115 * s.uniform()
                                               : 10 + 590 * s.uniform();
    const double len_s = std::round(len * 100) / 100;
    s.run(st, len_s);
    truth_s[static_cast<int>(st)] += len_s;
    truth_bouts += st == state::walking;
    last = st;
  }
  const auto b = build(s.samples());
  double got_s[3] = {0, 0, 0};
  long bouts = 0, steps = 0;
  for (const auto& e : b.episodes) {
    got_s[static_cast<int>(e.st)] += e.covered_s();
    if (e.st == state::walking) {
      ++bouts;
      steps += e.steps;
    }
  }
  const double truth_steps = 2 * truth_s[1];  // the stream's gait: one strike per foot per second
  EXPECT_NEAR(got_s[1], truth_s[1], 0.05 * truth_s[1]);
  EXPECT_NEAR(got_s[0], truth_s[0], 0.05 * truth_s[0]);
  EXPECT_NEAR(static_cast<double>(bouts), static_cast<double>(truth_bouts), 0.1 * static_cast<double>(truth_bouts));
  EXPECT_NEAR(static_cast<double>(steps), truth_steps, 0.05 * truth_steps);
  RecordProperty("walking_error_pct", std::to_string(100 * (got_s[1] - truth_s[1]) / truth_s[1]));
  RecordProperty("bouts", std::to_string(bouts) + "/" + std::to_string(truth_bouts));
}
