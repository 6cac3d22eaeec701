#pragma once
// Mean and population standard deviation (ddof 0), as METHOD.md uses them for ApEn's r and for
// the delay figures.

#include <cmath>
#include <limits>
#include <span>

namespace insoled::core {

// NaN for an empty span.
inline double mean_of(std::span<const double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

// sqrt(mean of squared deviations); NaN for an empty span.
inline double population_sd(std::span<const double> v) {
  const double mu = mean_of(v);
  double ss = 0;
  for (double x : v) ss += (x - mu) * (x - mu);
  return v.empty() ? mu : std::sqrt(ss / static_cast<double>(v.size()));
}

}  // namespace insoled::core
