#include "core/classify/post_filter.hpp"

#include <vector>

#include <gtest/gtest.h>

using namespace insoled::core;

namespace {

std::vector<state> run(post_filter& f, const std::vector<double>& p) {
  std::vector<state> out;
  for (double v : p) out.push_back(f.apply({v >= 0.5 ? state::walking : state::standing, v}).state);
  return out;
}

constexpr auto S = state::standing;
constexpr auto W = state::walking;

}  // namespace

TEST(post_filter, off_is_the_plain_half_rule) {
  post_filter f;
  EXPECT_FALSE(f.params().enabled());
  EXPECT_EQ(run(f, {0.1, 0.6, 0.4, 0.5}), (std::vector<state>{S, W, S, W}));
}

TEST(post_filter, minimum_duration_drops_short_blips_and_delays_changes) {
  post_filter f({0.0, 3});
  EXPECT_EQ(run(f, {0, 1, 1, 0, 1, 1, 1, 1}), (std::vector<state>{S, S, S, S, S, S, W, W}));
}

TEST(post_filter, hysteresis_holds_the_state_between_the_bands) {
  post_filter f({0.2, 1});
  EXPECT_EQ(run(f, {0.1, 0.6, 0.71, 0.4, 0.31, 0.29}), (std::vector<state>{S, S, W, W, W, S}));
}

TEST(post_filter, off_feet_passes_through_and_reset_forgets) {
  post_filter f({0.0, 3});
  EXPECT_EQ(f.apply({state::off_feet, 0}).state, state::off_feet);
  run(f, {1, 1, 1, 1});
  f.reset();
  EXPECT_EQ(run(f, {0}), (std::vector<state>{S}));
}
