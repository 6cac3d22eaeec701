#include "core/wire/clock_mapper.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace insoled::core {

clock_mapper::clock_mapper(const clock_mapper_params& params) : params_(params) {
  assert(params.window_s > 0 && params.windows >= 2);
}

void clock_mapper::anchor(std::int64_t unwrapped_ms, double host_arrival_s) {
  anchored_ = true;
  anchor_ms_ = unwrapped_ms;
  base_host_s_ = host_arrival_s;
  window_index_ = 0;
  have_window_min_ = false;
  minima_.clear();
  have_fit_ = false;  // drift_ is kept: the crystal did not change
}

void clock_mapper::close_window() {
  if (!have_window_min_) return;
  minima_.push_back(window_min_);
  if (minima_.size() > params_.windows) minima_.pop_front();
  have_window_min_ = false;
  if (minima_.size() < 2) return;
  // Least squares offset = a + b * device_s through the window minima.
  const double n = static_cast<double>(minima_.size());
  double sx = 0, sy = 0;
  for (const auto& p : minima_) sx += p.device_s, sy += p.offset_s;
  const double mx = sx / n, my = sy / n;
  double sxx = 0, sxy = 0;
  for (const auto& p : minima_) {
    sxx += (p.device_s - mx) * (p.device_s - mx);
    sxy += (p.device_s - mx) * (p.offset_s - my);
  }
  if (sxx <= 0) return;
  drift_ = sxy / sxx;
  fit_offset_s_ = my - drift_ * mx;
  have_fit_ = true;
}

double clock_mapper::offset_at(double device_s) const {
  if (have_fit_) return fit_offset_s_ + drift_ * device_s;
  // Lowest offset seen since the anchor, carried forward with the last known drift.
  double best = window_min_.offset_s - drift_ * window_min_.device_s;
  for (const auto& p : minima_) best = std::min(best, p.offset_s - drift_ * p.device_s);
  return best + drift_ * device_s;
}

double clock_mapper::map(std::uint32_t device_ms, double host_arrival_s) {
  const auto resets = unwrap_.clock_resets();
  const std::int64_t unwrapped_ms = unwrap_.elapsed_ms(device_ms);
  if (!anchored_ || unwrap_.clock_resets() != resets) {  // first, relinked, or went backwards
    anchor(unwrapped_ms, host_arrival_s);
  } else {
    const double next_device_s = static_cast<double>(unwrapped_ms - anchor_ms_) * 1e-3;
    // Arrived earlier than the mapping says it was taken: the device clock jumped forward.
    if (host_arrival_s - base_host_s_ - next_device_s < offset_at(next_device_s) - params_.resync_s)
      anchor(unwrapped_ms, host_arrival_s);
  }
  device_ms_ = unwrapped_ms - anchor_ms_;
  const double device_s = static_cast<double>(device_ms_) * 1e-3;
  const auto index = static_cast<std::int64_t>(std::floor(device_s / params_.window_s));
  if (index != window_index_) {
    close_window();
    window_index_ = index;
  }
  const double offset_s = host_arrival_s - base_host_s_ - device_s;
  if (!have_window_min_ || offset_s < window_min_.offset_s) {
    window_min_ = {device_s, offset_s};
    have_window_min_ = true;
  }
  double t = base_host_s_ + device_s + offset_at(device_s);
  if (have_output_ && t < last_out_s_ + params_.min_step_s) t = last_out_s_ + params_.min_step_s;
  have_output_ = true;
  last_out_s_ = t;
  return t;
}

}  // namespace insoled::core
