#pragma once
// Approximate entropy (eq. 9-12, METHOD.md section 2): vectors X(i) = [x_i .. x_{i+m-1}],
// Chebyshev distance, C_i^m(r) = #{j : d[X(i), X(j)] <= r} / (N - m + 1) with self-matches,
// Phi^m = mean of ln C_i^m, ApEn = Phi^m - Phi^{m+1}.

#include <cstddef>
#include <optional>
#include <span>

namespace insoled::core {

inline constexpr std::size_t apen_min_samples = 15;  // fewer are refused

// r = r_factor * SD, the population SD (ddof 0) of `x`. 0 for an empty series.
double apen_tolerance(std::span<const double> x, double r_factor = 0.2);

// ApEn(m, r) with the absolute tolerance `r` (>= 0). Refused (nullopt) when x.size() < 15 or
// m == 0. Grid-based: the vectors are sorted into cells of side r over their first two values, so
// each is compared only with those in the 3 x 3 cells around its own; O(N log N + N k m) for k
// such candidates, against N^2 m for the naive loop. Counts are exact (the same as the naive loop).
std::optional<double> approximate_entropy(std::span<const double> x, std::size_t m, double r);

// The same by the naive O(N^2 m) double loop: the baseline for the benchmark and the tests.
std::optional<double> approximate_entropy_naive(std::span<const double> x, std::size_t m, double r);

}  // namespace insoled::core
