#include "core/insole/calibration.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace insoled::core {

namespace {

constexpr double saturated_adc = adc_max - 1;  // 4094: counts at or above 4095 clamp here

double divider_force_n(double f0_n, double adc) { return f0_n * adc / (adc_max - adc); }

double interpolate(const std::vector<calibration_point>& t, double adc) {
  if (adc <= t.front().adc) return t.front().force_n;
  if (adc >= t.back().adc) return t.back().force_n;
  auto hi = std::upper_bound(t.begin(), t.end(), adc, [](double a, const calibration_point& p) { return a < p.adc; });
  auto lo = hi - 1;
  const double f = (adc - lo->adc) / (hi->adc - lo->adc);
  return lo->force_n + f * (hi->force_n - lo->force_n);
}

}  // namespace

calibration::calibration(std::array<sensor_calibration, sensor_count> sensors) : sensors_(std::move(sensors)) {
  for ([[maybe_unused]] const auto& s : sensors_) {
    assert(s.table.empty() || s.table.size() >= 2);
    assert(std::is_sorted(s.table.begin(), s.table.end(), [](const auto& a, const auto& b) { return a.adc < b.adc; }));
  }
}

double calibration::to_newtons(std::size_t i, std::uint16_t adc) const {
  const double a = std::min<double>(adc, saturated_adc);
  const auto& s = sensors_[i];
  return s.table.empty() ? divider_force_n(s.f0_n, a) : interpolate(s.table, a);
}

force_array calibration::full_scale_n() const {
  force_array out{};
  for (std::size_t k = 0; k < sensor_count; ++k) out[k] = to_newtons(k, adc_max - 1);
  return out;
}

force_array calibration::to_newtons(const adc_array& adc) const {
  force_array f;
  for (std::size_t i = 0; i < sensor_count; ++i) f[i] = to_newtons(i, adc[i]);
  return f;
}

std::uint16_t calibration::to_adc(std::size_t i, double force_n) const {
  const auto& s = sensors_[i];
  double a;
  if (s.table.empty()) {
    // Invert F = F0 a / (4095 - a):  a = 4095 F / (F0 + F).
    const double f = std::max(0.0, force_n);
    a = adc_max * f / (s.f0_n + f);
  } else {
    // Tables are monotone in practice; search the count whose force is nearest.
    std::uint16_t lo = 0, hi = static_cast<std::uint16_t>(saturated_adc);
    while (lo < hi) {
      const auto mid = static_cast<std::uint16_t>((lo + hi) / 2);
      if (to_newtons(i, mid) < force_n)
        lo = static_cast<std::uint16_t>(mid + 1);
      else
        hi = mid;
    }
    a = lo;
    if (lo > 0 &&
        std::abs(to_newtons(i, static_cast<std::uint16_t>(lo - 1)) - force_n) < std::abs(to_newtons(i, lo) - force_n))
      a = lo - 1;
  }
  return static_cast<std::uint16_t>(std::clamp(std::lround(a), 0L, static_cast<long>(saturated_adc)));
}

}  // namespace insoled::core
