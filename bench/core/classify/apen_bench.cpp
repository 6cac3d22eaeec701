// ApEn of 10,000 samples with m = 2, r = 0.2 SD (target < 50 ms), against the naive O(N^2 m)
// double loop.
#include <cmath>
#include <vector>

#include <benchmark/benchmark.h>

#include "core/classify/apen.hpp"

namespace {

using namespace insoled::core;

// A COP_dot-like series: a 1 Hz gait rhythm plus noise.
std::vector<double> series(std::size_t n) {
  std::vector<double> x;
  unsigned s = 7;
  for (std::size_t k = 0; k < n; ++k) {
    s = s * 1103515245u + 12345u;
    const double noise = static_cast<double>((s >> 8) & 0xffff) / 65536.0 - 0.5;
    x.push_back(50 * std::sin(0.0628 * static_cast<double>(k)) + 20 * noise);
  }
  return x;
}

void bm_apen_grid_10k(benchmark::State& st) {
  const auto x = series(10000);
  const double r = apen_tolerance(x, 0.2);
  for (auto _ : st) benchmark::DoNotOptimize(approximate_entropy(x, 2, r));
}
BENCHMARK(bm_apen_grid_10k)->Unit(benchmark::kMillisecond);

void bm_apen_naive_10k(benchmark::State& st) {
  const auto x = series(10000);
  const double r = apen_tolerance(x, 0.2);
  for (auto _ : st) benchmark::DoNotOptimize(approximate_entropy_naive(x, 2, r));
}
BENCHMARK(bm_apen_naive_10k)->Unit(benchmark::kMillisecond);

}  // namespace
