#include "core/surrogate.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <unsupported/Eigen/FFT>

namespace insoled::core {

std::vector<double> phase_randomised_surrogate(std::span<const double> x, std::uint64_t seed) {
  const std::size_t n = x.size();
  if (n < 3) return {x.begin(), x.end()};
  Eigen::FFT<double> fft;
  std::vector<double> time(x.begin(), x.end());
  std::vector<std::complex<double>> freq;
  fft.fwd(freq, time);
  std::uint64_t s = seed;
  const auto uniform = [&s] {  // splitmix64, the same everywhere
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  };
  for (std::size_t k = 1; k < (n + 1) / 2; ++k) {
    const double phase = 2 * std::numbers::pi * uniform();
    freq[k] = std::polar(std::abs(freq[k]), phase);
    freq[n - k] = std::conj(freq[k]);
  }
  fft.inv(time, freq);
  return time;
}

}  // namespace insoled::core
