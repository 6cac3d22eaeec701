#include "core/classify/run_bridge.hpp"

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "tests/core/classify/decision_runs.hpp"

using namespace insoled::core;

namespace {

using namespace insoled::test;

// Streams `in` through a bridge and returns every decision with the number of inputs that had
// been pushed when it came out.
released run(std::size_t bridge, const std::vector<state>& in, std::size_t confirm = 0) {
  run_bridge b(bridge, confirm);
  return run(b, input{in, std::vector<std::uint8_t>(in.size(), 0)});
}

// The rule written offline, run by run from the left: a run of standing or walking shorter than
// `bridge` whose neighbours on both sides (the left one as already decided) are the other of
// the two, each at least `confirm` long (the left one as decided), takes their state.
std::vector<state> offline(std::size_t bridge, std::size_t confirm, const std::vector<state>& in) {
  std::vector<state> out = in;
  std::size_t i = 0;
  while (i < in.size()) {
    std::size_t j = i;
    while (j < in.size() && in[j] == in[i]) ++j;
    std::size_t after = j;
    while (after < in.size() && in[after] == in[j]) ++after;
    std::size_t before = i;
    while (before > 0 && out[before - 1] == out[i - 1]) --before;
    const std::size_t need = std::max<std::size_t>(confirm, 1);
    if (i > 0 && j < in.size() && j - i < bridge && in[i] != O && out[i - 1] != O && out[i - 1] != in[i] &&
        in[j] == out[i - 1] && after - j >= need && i - before >= need)
      for (std::size_t k = i; k < j; ++k) out[k] = out[i - 1];
    i = j;
  }
  return out;
}

std::vector<state> repeat(std::initializer_list<std::pair<state, int>> runs) {
  std::vector<state> v;
  for (auto [s, n] : runs) v.insert(v.end(), static_cast<std::size_t>(n), s);
  return v;
}

}  // namespace

TEST(run_bridge, a_pause_shorter_than_the_bridge_inside_a_walk_is_walking) {
  const auto in = repeat({{W, 10}, {S, 4}, {W, 10}});
  EXPECT_EQ(run(5, in).states, repeat({{W, 24}}));
  // As long as the bridge or longer: a stop.
  EXPECT_EQ(run(4, in).states, in);
}

TEST(run_bridge, only_where_the_state_around_comes_back_for_the_confirmation) {
  // The end of a walk: standing, a last weight shift read as walking, standing for good.
  const auto stop = repeat({{W, 20}, {S, 4}, {W, 2}, {S, 20}});
  EXPECT_EQ(run(10, stop, 3).states, repeat({{W, 20}, {S, 26}}));  // the stop stays where it was
  EXPECT_EQ(run(10, stop, 0).states, repeat({{W, 26}, {S, 20}}));  // unconfirmed: 60 ms late
  // The start of a walk: walking for a moment, standing, then walking for good.
  const auto start = repeat({{S, 20}, {W, 2}, {S, 4}, {W, 20}});
  EXPECT_EQ(run(10, start, 3).states, repeat({{S, 26}, {W, 20}}));  // the flicker is standing again
  // Flicker and pause both shorter than the confirmation: nothing around them held, nothing is
  // bridged (bridging the pause would start the walk at the flicker, 40 ms early).
  const auto unsure = repeat({{S, 20}, {W, 2}, {S, 2}, {W, 20}});
  EXPECT_EQ(run(10, unsure, 3).states, unsure);
  // A pause inside a walk that goes on is bridged all the same.
  EXPECT_EQ(run(10, repeat({{W, 20}, {S, 4}, {W, 20}}), 3).states, repeat({{W, 44}}));
  run_bridge b(10, 3);
  EXPECT_EQ(b.lag_samples(), 12u);
}

TEST(run_bridge, a_flicker_inside_standing_is_standing) {
  EXPECT_EQ(run(3, repeat({{S, 5}, {W, 2}, {S, 5}})).states, repeat({{S, 12}}));
}

TEST(run_bridge, transitions_are_not_moved_and_the_lag_is_fixed) {
  const auto in = repeat({{S, 20}, {W, 30}, {S, 20}});
  const auto out = run(8, in);
  EXPECT_EQ(out.states, in);
  run_bridge b(8);
  EXPECT_EQ(b.lag_samples(), 7u);
  // Every decision comes out 7 samples after its own, except those the end releases.
  for (std::size_t k = 0; k + 7 < in.size(); ++k) EXPECT_EQ(out.pushed_at[k], k + 8) << k;
}

TEST(run_bridge, runs_next_to_off_feet_and_the_first_run_are_kept) {
  EXPECT_EQ(run(5, repeat({{W, 2}, {S, 6}})).states, repeat({{W, 2}, {S, 6}}));
  EXPECT_EQ(run(5, repeat({{W, 6}, {S, 2}, {O, 6}})).states, repeat({{W, 6}, {S, 2}, {O, 6}}));
  EXPECT_EQ(run(5, repeat({{O, 6}, {S, 2}, {O, 6}})).states, repeat({{O, 6}, {S, 2}, {O, 6}}));
  EXPECT_EQ(run(5, repeat({{W, 6}, {O, 2}, {W, 6}})).states, repeat({{W, 6}, {O, 2}, {W, 6}}));
}

TEST(run_bridge, finish_releases_everything_and_keeps_the_open_run) {
  run_bridge b(10);
  for (state s : repeat({{W, 12}, {S, 3}})) b.push(s);
  std::vector<state> out;
  while (b.ready()) out.push_back(b.pop());
  EXPECT_EQ(out.size(), 6u);
  EXPECT_EQ(b.pending(), 9u);
  b.finish();
  while (b.ready()) out.push_back(b.pop());
  EXPECT_EQ(out, repeat({{W, 12}, {S, 3}}));  // the stop was not bridged: nothing came after it
  // A new stream: its first run has nothing to its left.
  for (state s : repeat({{S, 3}, {W, 10}})) b.push(s);
  b.finish();
  out.clear();
  while (b.ready()) out.push_back(b.pop());
  EXPECT_EQ(out, repeat({{S, 3}, {W, 10}}));
}

TEST(run_bridge, no_bridge_passes_every_decision_at_once) {
  for (std::size_t bridge : {0u, 1u}) {
    const auto in = repeat({{W, 1}, {S, 1}, {W, 1}, {O, 1}});
    const auto out = run(bridge, in);
    EXPECT_EQ(out.states, in);
    EXPECT_EQ(out.pushed_at, (std::vector<std::size_t>{1, 2, 3, 4}));
  }
}

TEST(run_bridge, streaming_agrees_with_the_rule_written_offline) {
  std::mt19937 gen(7);
  std::discrete_distribution<int> pick({6, 6, 1});
  std::uniform_int_distribution<int> length(1, 12);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<state> in;
    while (in.size() < 200) in.insert(in.end(), static_cast<std::size_t>(length(gen)), static_cast<state>(pick(gen)));
    const std::size_t bridge = static_cast<std::size_t>(trial % 9);
    const std::size_t confirm = static_cast<std::size_t>(trial % 4);
    ASSERT_EQ(run(bridge, in, confirm).states, offline(bridge, confirm, in))
        << "trial " << trial << ", bridge " << bridge << ", confirm " << confirm;
  }
}

namespace {

std::vector<state> runs(std::initializer_list<std::pair<state, std::size_t>> parts) {
  std::vector<state> out;
  for (const auto& [s, n] : parts) out.insert(out.end(), n, s);
  return out;
}

std::vector<state> advanced(std::size_t bridge, std::size_t confirm, std::size_t advance, const std::vector<state>& in,
                            std::vector<std::size_t>* pushed_at = nullptr) {
  run_bridge b(bridge, confirm, advance);
  std::vector<state> out;
  for (std::size_t i = 0; i < in.size(); ++i) {
    b.push(in[i]);
    while (b.ready()) {
      out.push_back(b.pop());
      if (pushed_at) pushed_at->push_back(i + 1);
    }
  }
  b.finish();
  while (b.ready()) {
    out.push_back(b.pop());
    if (pushed_at) pushed_at->push_back(in.size());
  }
  return out;
}

}  // namespace

TEST(run_bridge, stop_advance_moves_the_end_of_a_walk_earlier_and_not_its_start) {
  const auto in = runs({{S, 20}, {W, 30}, {S, 40}});
  EXPECT_EQ(advanced(0, 0, 10, in), runs({{S, 20}, {W, 20}, {S, 50}}));
}

TEST(run_bridge, stop_advance_leaves_a_walk_open_at_the_end_or_ending_off_feet) {
  const auto open = runs({{S, 20}, {W, 30}});
  EXPECT_EQ(advanced(0, 0, 10, open), open);
  const auto off = runs({{S, 20}, {W, 30}, {O, 40}});
  EXPECT_EQ(advanced(0, 0, 10, off), off);
}

TEST(run_bridge, stop_advance_turns_a_walk_no_longer_than_it_into_standing) {
  EXPECT_EQ(advanced(0, 0, 10, runs({{S, 20}, {W, 10}, {S, 20}})), runs({{S, 50}}));
  EXPECT_EQ(advanced(0, 0, 10, runs({{S, 20}, {W, 11}, {S, 20}})), runs({{S, 20}, {W, 1}, {S, 30}}));
}

TEST(run_bridge, stop_advance_acts_on_the_bridged_decisions) {
  // The 5 standing samples inside the walk are bridged, so only the walk's real end moves.
  const auto in = runs({{S, 30}, {W, 30}, {S, 5}, {W, 30}, {S, 80}});
  EXPECT_EQ(advanced(10, 2, 10, in), runs({{S, 30}, {W, 55}, {S, 90}}));
}

TEST(run_bridge, stop_advance_adds_its_samples_to_the_lag) {
  const run_bridge b(10, 2, 7);
  EXPECT_EQ(b.lag_samples(), 9u + 2u + 7u);
  EXPECT_EQ(run_bridge(0, 0, 7).lag_samples(), 7u);
  std::vector<std::size_t> at;
  const auto in = runs({{S, 30}, {W, 30}, {S, 40}});
  const auto out = advanced(10, 2, 7, in, &at);
  ASSERT_EQ(out.size(), in.size());
  for (std::size_t i = 0; i + 18 < in.size(); ++i) EXPECT_EQ(at[i], i + 1 + 18) << i;
  // The stream starts again after the last decision of a finished one.
  run_bridge again(10, 2, 7);
  for (const state s : in) {
    again.push(s);
    while (again.ready()) again.pop();
  }
  again.finish();
  while (again.ready()) again.pop();
  EXPECT_EQ(again.pending(), 0u);
  again.push(W);
  EXPECT_FALSE(again.ready());
}
