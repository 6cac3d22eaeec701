#include "core/classify/apen.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

#include "core/base/population_stats.hpp"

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
  return x.empty() ? 0.0 : r_factor * population_sd(x);
}

std::optional<double> approximate_entropy(std::span<const double> x, std::size_t m, double r) {
  const std::size_t n = x.size();
  if (n < apen_min_samples || m == 0 || m + 1 >= n) return std::nullopt;
  const std::size_t n_m = n - m + 1, n_m1 = n - m, w = m + 1;
  // Grid of cells of side h >= r over the first one or two values of each vector: vectors within
  // r of each other lie in the same or adjacent cells. Sorting by cell gives each cell a block.
  const auto [lo_it, hi_it] = std::minmax_element(x.begin(), x.end());
  const double lo = *lo_it, range = *hi_it - *lo_it;  // lo: clang 14 cannot capture a binding
  const double h = r > 0 ? r * (1 + 1e-9) : (range > 0 ? range * 1e-6 : 1.0);
  const std::size_t dims = std::min<std::size_t>(m, 2);
  using cell = std::pair<std::int64_t, std::int64_t>;
  const auto cell_of = [&](std::size_t i) {
    const auto c = [&](double v) { return static_cast<std::int64_t>(std::floor((v - lo) / h)); };
    return cell{c(x[i]), dims > 1 ? c(x[i + 1]) : 0};
  };
  std::vector<std::size_t> idx(n_m);
  std::iota(idx.begin(), idx.end(), std::size_t{0});
  std::vector<cell> cells(n_m);
  for (std::size_t i = 0; i < n_m; ++i) cells[i] = cell_of(i);
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return cells[a] < cells[b]; });
  // Each vector's m + 1 values in sorted order; the last is NaN where X(i) has no (m+1)th value,
  // so it never matches at length m + 1.
  std::vector<double> v(n_m * w);
  for (std::size_t p = 0; p < n_m; ++p) {
    const std::size_t i = idx[p];
    for (std::size_t k = 0; k < m; ++k) v[p * w + k] = x[i + k];
    v[p * w + m] = i < n_m1 ? x[i + m] : std::numeric_limits<double>::quiet_NaN();
  }
  struct block {
    cell c;
    std::size_t begin, end;
  };
  std::vector<block> blocks;
  for (std::size_t p = 0; p < n_m; ++p) {
    const cell c = cells[idx[p]];
    if (blocks.empty() || blocks.back().c != c) blocks.push_back({c, p, p});
    blocks.back().end = p + 1;
  }
  std::vector<std::size_t> cm(n_m, 0), cm1(n_m, 0);  // per sorted position, self included
  const std::int64_t reach1 = dims > 1 ? 1 : 0;
  for (const block& b : blocks) {
    for (std::int64_t d0 = -1; d0 <= 1; ++d0)
      for (std::int64_t d1 = -reach1; d1 <= reach1; ++d1) {
        const cell want{b.c.first + d0, b.c.second + d1};
        const auto it =
            std::lower_bound(blocks.begin(), blocks.end(), want, [](const block& a, const cell& c) { return a.c < c; });
        if (it == blocks.end() || it->c != want) continue;
        for (std::size_t p = b.begin; p < b.end; ++p) {
          const double* a = &v[p * w];
          std::size_t c_m = 0, c_m1 = 0;
          for (std::size_t q = it->begin; q < it->end; ++q) {
            const double* o = &v[q * w];
            bool match = true;
            for (std::size_t k = 0; k < m && match; ++k) match = std::abs(a[k] - o[k]) <= r;
            if (!match) continue;
            ++c_m;
            c_m1 += std::abs(a[m] - o[m]) <= r;  // false when either value is NaN
          }
          cm[p] += c_m;
          cm1[p] += c_m1;
        }
      }
  }
  // The Phi sums run over all vectors, so the sorted order can stay; X(n_m - 1) has no X^{m+1}.
  std::vector<std::size_t> cm1_only;
  cm1_only.reserve(n_m1);
  for (std::size_t p = 0; p < n_m; ++p)
    if (idx[p] < n_m1) cm1_only.push_back(cm1[p]);
  return from_counts(cm, n_m, cm1_only, n_m1);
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
