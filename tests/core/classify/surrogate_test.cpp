#include "core/classify/surrogate.hpp"

#include <cmath>
#include <complex>
#include <numeric>
#include <unsupported/Eigen/FFT>
#include <vector>

#include <gtest/gtest.h>

using namespace insoled::core;

namespace {

std::vector<double> amplitudes(const std::vector<double>& x) {
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> f;
  std::vector<double> t = x;
  fft.fwd(f, t);
  std::vector<double> a;
  for (const auto& c : f) a.push_back(std::abs(c));
  return a;
}

std::vector<double> series(std::size_t n) {
  std::vector<double> x;
  for (std::size_t i = 0; i < n; ++i) {
    const double k = static_cast<double>(i);
    x.push_back(std::sin(0.3 * k) + 0.5 * std::sin(1.7 * k) + 0.01 * static_cast<double>(i % 13));
  }
  return x;
}

}  // namespace

TEST(surrogate, keeps_length_mean_and_amplitude_spectrum) {
  for (std::size_t n : {256u, 255u, 300u}) {
    const auto x = series(n);
    const auto s = phase_randomised_surrogate(x, 7);
    ASSERT_EQ(s.size(), n);
    EXPECT_NEAR(std::accumulate(s.begin(), s.end(), 0.0), std::accumulate(x.begin(), x.end(), 0.0), 1e-9);
    const auto ax = amplitudes(x), as = amplitudes(s);
    for (std::size_t k = 0; k < n; ++k) EXPECT_NEAR(as[k], ax[k], 1e-8) << n << " bin " << k;
    double diff = 0;
    for (std::size_t k = 0; k < n; ++k) diff += std::abs(s[k] - x[k]);
    EXPECT_GT(diff, 1.0);  // the phases did change
  }
}

TEST(surrogate, is_deterministic_for_a_seed) {
  const auto x = series(128);
  EXPECT_EQ(phase_randomised_surrogate(x, 3), phase_randomised_surrogate(x, 3));
  EXPECT_NE(phase_randomised_surrogate(x, 3), phase_randomised_surrogate(x, 4));
}
