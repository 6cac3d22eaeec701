#include "core/classify/surrogate.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <unsupported/Eigen/FFT>

#include "core/base/seeded_rng.hpp"

namespace insoled::core {

std::vector<double> phase_randomised_surrogate(std::span<const double> x, std::uint64_t seed) {
  const std::size_t n = x.size();
  if (n < 3) return {x.begin(), x.end()};
  Eigen::FFT<double> fft;
  std::vector<double> time(x.begin(), x.end());
  std::vector<std::complex<double>> freq;
  fft.fwd(freq, time);
  seeded_rng gen(seed);  // the same phases with every standard library
  for (std::size_t k = 1; k < (n + 1) / 2; ++k) {
    const double phase = 2 * std::numbers::pi * gen.uniform();
    freq[k] = std::polar(std::abs(freq[k]), phase);
    freq[n - k] = std::conj(freq[k]);
  }
  fft.inv(time, freq);
  return time;
}

}  // namespace insoled::core
