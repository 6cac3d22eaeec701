#include "core/apen.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace insoled::core {

namespace {

// eq. 11-12 from the match counts (self-matches included, so every count is >= 1).
double from_counts(const std::vector<std::size_t>& cm, std::size_t n_m, const std::vector<std::size_t>& cm1,
                   std::size_t n_m1) {
  double phi_m = 0, phi_m1 = 0;
  for (std::size_t i = 0; i < n_m; ++i) phi_m += std::log(static_cast<double>(cm[i]) / static_cast<double>(n_m));
  for (std::size_t i = 0; i < n_m1; ++i) phi_m1 += std::log(static_cast<double>(cm1[i]) / static_cast<double>(n_m1));
  return phi_m / static_cast<double>(n_m) - phi_m1 / static_cast<double>(n_m1);
}

}  // namespace

double apen_tolerance(std::span<const double> x, double r_factor) {
  if (x.empty()) return 0;
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
  double ss = 0;
  for (double v : x) ss += (v - mean) * (v - mean);
  return r_factor * std::sqrt(ss / static_cast<double>(x.size()));
}

std::optional<double> approximate_entropy(std::span<const double> x, std::size_t m, double r) {
  const std::size_t n = x.size();
  if (n < apen_min_samples || m == 0 || m + 1 >= n) return std::nullopt;
  const std::size_t n_m = n - m + 1, n_m1 = n - m, w = m + 1;
  std::vector<std::size_t> idx(n_m);
  std::iota(idx.begin(), idx.end(), std::size_t{0});
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  // Each vector's m + 1 values, in sorted order; the last is NaN where X(i) has no (m+1)th value,
  // so it never matches at length m + 1.
  std::vector<double> v(n_m * w);
  for (std::size_t p = 0; p < n_m; ++p) {
    const std::size_t i = idx[p];
    for (std::size_t k = 0; k < m; ++k) v[p * w + k] = x[i + k];
    v[p * w + m] = i < n_m1 ? x[i + m] : std::numeric_limits<double>::quiet_NaN();
  }
  std::vector<std::size_t> cm(n_m, 0), cm1(n_m, 0);
  std::size_t lo = 0, hi = 0;  // candidate window [lo, hi) in sorted order
  for (std::size_t p = 0; p < n_m; ++p) {
    const double* a = &v[p * w];
    // A slack keeps the window a superset of the exact |a - b| <= r test done below.
    const double slack = 1e-9 * (r + std::abs(a[0])) + 1e-300;
    while (v[lo * w] < a[0] - r - slack) ++lo;
    if (hi < p + 1) hi = p + 1;
    while (hi < n_m && v[hi * w] <= a[0] + r + slack) ++hi;
    std::size_t c_m = 0, c_m1 = 0;
    for (std::size_t q = lo; q < hi; ++q) {
      const double* b = &v[q * w];
      bool match = true;
      for (std::size_t k = 0; k < m && match; ++k) match = std::abs(a[k] - b[k]) <= r;
      if (!match) continue;
      ++c_m;
      c_m1 += std::abs(a[m] - b[m]) <= r;
    }
    cm[idx[p]] = c_m;
    cm1[idx[p]] = c_m1;
  }
  return from_counts(cm, n_m, cm1, n_m1);
}

std::optional<double> approximate_entropy_naive(std::span<const double> x, std::size_t m, double r) {
  const std::size_t n = x.size();
  if (n < apen_min_samples || m == 0 || m + 1 >= n) return std::nullopt;
  const std::size_t n_m = n - m + 1, n_m1 = n - m;
  std::vector<std::size_t> cm(n_m, 0), cm1(n_m1, 0);
  for (std::size_t i = 0; i < n_m; ++i)
    for (std::size_t j = 0; j < n_m; ++j) {
      bool match = true;
      for (std::size_t k = 0; k < m && match; ++k) match = std::abs(x[i + k] - x[j + k]) <= r;
      if (!match) continue;
      ++cm[i];
      if (i < n_m1 && j < n_m1 && std::abs(x[i + m] - x[j + m]) <= r) ++cm1[i];
    }
  return from_counts(cm, n_m, cm1, n_m1);
}

}  // namespace insoled::core
