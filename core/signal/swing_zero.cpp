#include "core/signal/swing_zero.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace insoled::core {

swing_zero::swing_zero(double ratio, double fs_hz)
    : ratio_(ratio),
      min_run_(static_cast<std::size_t>(std::llround(min_swing_s * fs_hz))),
      max_run_(static_cast<std::size_t>(std::llround(max_swing_s * fs_hz))) {
  assert(ratio > 0 && ratio < 1);
  assert(fs_hz > 0);
}

void swing_zero::restore(const force_array& zeros_n) {
  for (std::size_t k = 0; k < sensor_count; ++k)
    zero_n_[k] = std::isfinite(zeros_n[k]) ? std::clamp(zeros_n[k], 0.0, max_zero_n) : 0.0;
  run_ = {0, 0};
}

force_array swing_zero::push(const force_array& raw_n) {
  force_array out;
  for (std::size_t k = 0; k < sensor_count; ++k) out[k] = std::max(0.0, raw_n[k] - zero_n_[k]);

  std::array<double, 2> sum{};
  for (std::size_t k = 0; k < sensor_count; ++k) sum[k / sensors_per_foot] += raw_n[k];
  for (std::size_t foot = 0; foot < 2; ++foot) {
    const double other = sum[1 - foot];
    const bool swing = other >= min_support_n && sum[foot] < ratio_ * other;
    const std::size_t first = foot * sensors_per_foot, last = first + sensors_per_foot;
    if (swing) {
      for (std::size_t k = first; k < last; ++k)
        run_min_n_[k] = run_[foot] == 0 ? raw_n[k] : std::min(run_min_n_[k], raw_n[k]);
      ++run_[foot];
    } else if (run_[foot] > 0) {
      if (run_[foot] >= min_run_ && run_[foot] <= max_run_)
        for (std::size_t k = first; k < last; ++k)
          zero_n_[k] = run_min_n_[k] < min_zero_n ? 0.0 : std::min(run_min_n_[k], max_zero_n);
      run_[foot] = 0;
    }
  }
  return out;
}

}  // namespace insoled::core
