#include "core/classify/tam.hpp"

#include <vector>

#include <gtest/gtest.h>

using namespace insoled::core;

namespace {

factor_values feet(double left_n, double right_n) {
  factor_values f;
  f.grf_l_n = left_n;
  f.grf_r_n = right_n;
  f.grf_n = left_n + right_n;
  return f;
}

}  // namespace

TEST(tam, threshold_is_ten_percent_above_the_minimum_per_foot) {
  const std::vector<factor_values> cal = {feet(0, 10), feet(100, 30), feet(50, 110)};
  const auto p = fit_tam(cal);
  EXPECT_DOUBLE_EQ(p.left_th_n, 10.0);   // 0 + 0.1 * 100, eq. 14
  EXPECT_DOUBLE_EQ(p.right_th_n, 20.0);  // 10 + 0.1 * 100
}

TEST(tam, a_foot_below_its_threshold_is_walking_both_above_standing) {
  tam_classifier c({10, 20});
  EXPECT_EQ(c.classify(feet(40, 40)).state, state::standing);
  EXPECT_EQ(c.classify(feet(10, 20)).state, state::standing);  // at the threshold: contact
  EXPECT_EQ(c.classify(feet(9.9, 40)).state, state::walking);
  EXPECT_EQ(c.classify(feet(40, 19.9)).state, state::walking);
  EXPECT_EQ(c.classify(feet(40, 19.9)).walking_probability, 1.0);
  EXPECT_EQ(c.name(), "tam");
}

TEST(tam, shuffling_swing_foot_above_threshold_reads_as_standing) {
  // The paper's weakness: a swing foot that drags keeps its force above GRF_TH.
  tam_classifier c({10, 10});
  EXPECT_EQ(c.classify(feet(60, 12)).state, state::standing);
}
