#include "core/classify/cop_w_threshold.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <vector>

namespace insoled::core {

namespace {

constexpr std::size_t bin_count = 200;

std::vector<double> histogram(std::span<const double> v, double width) {
  std::vector<double> h(bin_count, 0.0);
  for (double x : v) {
    const auto k = static_cast<std::size_t>(std::clamp(x / width, 0.0, double(bin_count - 1)));
    h[k] += 1.0;
  }
  for (double& c : h) c /= static_cast<double>(v.size());
  return h;
}

}  // namespace

double fit_cop_w_threshold(std::span<const double> standing, std::span<const double> walking) {
  assert(!standing.empty() && !walking.empty());
  std::vector<double> all(standing.begin(), standing.end());
  all.insert(all.end(), walking.begin(), walking.end());
  const auto q = static_cast<std::ptrdiff_t>(0.995 * static_cast<double>(all.size() - 1));
  std::nth_element(all.begin(), all.begin() + q, all.end());
  const double top = std::max(all[static_cast<std::size_t>(q)], 1e-9);
  const double width = top / bin_count;
  const auto hs = histogram(standing, width);
  const auto hw = histogram(walking, width);
  const auto centre = [&](std::size_t k) { return (static_cast<double>(k) + 0.5) * width; };

  const auto mode_s = static_cast<std::size_t>(std::max_element(hs.begin(), hs.end()) - hs.begin());
  // d > 0: standing more likely. First bin above the standing mode where walking wins.
  std::size_t last_pos = mode_s;
  for (std::size_t k = mode_s + 1; k < bin_count; ++k) {
    const double d = hs[k] - hw[k];
    if (d > 0) {
      last_pos = k;
    } else if (d < 0) {
      if (k == last_pos + 1) {
        const double d0 = hs[last_pos] - hw[last_pos];
        return centre(last_pos) + width * d0 / (d0 - d);  // linear zero crossing
      }
      return 0.5 * (centre(last_pos + 1) + centre(k - 1));  // middle of the tie run
    }
  }
  return centre(bin_count - 1);  // walking never wins: (almost) everything is standing
}

}  // namespace insoled::core
