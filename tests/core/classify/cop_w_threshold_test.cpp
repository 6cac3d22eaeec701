#include "core/classify/cop_w_threshold.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

using namespace insoled::core;

namespace {

// Deterministic bell-shaped sample: 2000 values at the quantiles of a triangular distribution.
std::vector<double> bell(double centre, double half_width) {
  std::vector<double> v;
  for (int i = 0; i < 2000; ++i) {
    const double u = (i + 0.5) / 2000.0;
    const double z = u < 0.5 ? std::sqrt(2 * u) - 1 : 1 - std::sqrt(2 * (1 - u));
    v.push_back(centre + half_width * z);
  }
  return v;
}

}  // namespace

TEST(cop_w_threshold, separated_histograms_give_a_threshold_in_the_gap) {
  const std::vector<double> standing = {5, 10, 12, 15, 20, 20, 25};
  const std::vector<double> walking = {300, 350, 400, 420, 500};
  const double th = fit_cop_w_threshold(standing, walking);
  EXPECT_GT(th, 25);
  EXPECT_LT(th, 300);
}

TEST(cop_w_threshold, overlapping_symmetric_histograms_cross_in_the_middle) {
  const double th = fit_cop_w_threshold(bell(40, 40), bell(100, 40));
  EXPECT_NEAR(th, 70, 2.0);  // two equal triangles cross half-way between their modes
}

TEST(cop_w_threshold, walking_iff_at_or_above_threshold) {
  cop_w_classifier c(100);
  factor_values f;
  f.cop_w_deg_s = 99.9;
  EXPECT_EQ(c.classify(f).state, state::standing);
  f.cop_w_deg_s = 100;
  EXPECT_EQ(c.classify(f).state, state::walking);  // eq. 15
  EXPECT_EQ(c.name(), "cop_w");
}
