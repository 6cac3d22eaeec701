#include "core/classify/apen.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

using namespace insoled::core;

namespace {

double apen(const std::vector<double>& x) { return *approximate_entropy(x, 2, apen_tolerance(x, 0.2)); }

std::vector<double> lcg_mod_100(std::size_t n) {
  std::vector<double> v;
  std::uint64_t x = 1;
  for (std::size_t k = 1; k <= n; ++k) {
    x = (1103515245ULL * x + 12345ULL) % (1ULL << 31);
    v.push_back(static_cast<double>(x % 100));
  }
  return v;
}

}  // namespace

// The test vectors of METHOD.md section 2 (m = 2, r = 0.2 SD).
TEST(apen, sine_matches_the_method_test_vector) {
  std::vector<double> x;
  for (int k = 0; k < 300; ++k) x.push_back(std::sin(2 * std::numbers::pi * k / 25));
  EXPECT_NEAR(apen(x), 0.183730132129, 1e-9);
}

TEST(apen, periodic_series_is_near_zero) {
  std::vector<double> x;
  for (int k = 0; k < 100; ++k) x.push_back(k % 7);
  EXPECT_NEAR(apen(x), 0.000301093913, 1e-11);
}

TEST(apen, constant_series_is_zero) {
  const std::vector<double> x(50, 5.0);
  EXPECT_EQ(apen(x), 0.0);
}

TEST(apen, lcg_series_matches_the_method_test_vector) { EXPECT_NEAR(apen(lcg_mod_100(300)), 1.143867614944, 1e-9); }

TEST(apen, fewer_than_15_samples_are_refused) {
  std::vector<double> x(14, 1.0);
  x[3] = 2;
  EXPECT_FALSE(approximate_entropy(x, 2, 0.1).has_value());
  EXPECT_FALSE(approximate_entropy_naive(x, 2, 0.1).has_value());
  x.push_back(3);
  EXPECT_TRUE(approximate_entropy(x, 2, 0.1).has_value());
  EXPECT_FALSE(approximate_entropy(x, 0, 0.1).has_value());
}

TEST(apen, sort_based_search_equals_the_naive_loop) {
  const auto x = lcg_mod_100(2000);  // many ties: exact boundaries matter
  for (std::size_t m : {1u, 2u, 3u})
    for (double rf : {0.0, 0.1, 0.2, 0.5}) {
      const double r = apen_tolerance(x, rf);
      // Same counts; only the order of the log sums differs.
      EXPECT_NEAR(*approximate_entropy(x, m, r), *approximate_entropy_naive(x, m, r), 1e-12) << m << " " << rf;
    }
}

TEST(apen, grid_search_equals_the_naive_loop_on_a_smooth_series) {
  std::vector<double> x;
  for (int k = 0; k < 1500; ++k) x.push_back(std::sin(0.05 * k) + 0.3 * std::sin(0.71 * k));
  for (std::size_t m : {1u, 2u, 3u}) {
    const double r = apen_tolerance(x, 0.2);
    EXPECT_NEAR(*approximate_entropy(x, m, r), *approximate_entropy_naive(x, m, r), 1e-12) << m;
  }
}

TEST(apen, tolerance_uses_the_population_sd) {
  const std::vector<double> x = {1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(apen_tolerance(x, 0.2), 0.2 * std::sqrt(1.25));
}
