#include "core/signal/factors.hpp"

#include <cassert>
#include <cmath>
#include <numbers>

namespace insoled::core {

namespace {

constexpr double rad_to_deg = 180.0 / std::numbers::pi;

// Mean of the positions of sensors [first, first + count), the COP before any contact.
double mean_of(const std::array<double, sensor_count>& v, std::size_t first, std::size_t count) {
  double s = 0;
  for (std::size_t i = first; i < first + count; ++i) s += v[i];
  return s / static_cast<double>(count);
}

}  // namespace

std::array<double, ann_input_count> ann_inputs(const factor_values& f) {
  return {f.grf_n,    f.cop_x_m,  f.cop_y_m,          f.cop_lx_m,      f.cop_rx_m,
          f.cop_ly_m, f.cop_ry_m, f.cop_gradient_deg, f.cop_dot_deg_s, f.cop_w_deg_s};
}

bool is_sample_gap(double previous_t_s, double t_s, double fs_hz) { return t_s - previous_t_s > 1.5 / fs_hz; }

factor_stream::factor_stream(const sensor_geometry& geometry, double fs_hz, const factor_params& params)
    : geometry_(geometry), fs_hz_(fs_hz), params_(params), window_(params.window_n, 0.0) {
  assert(fs_hz > 0);
  assert(params.window_n >= 1);
  assert(params.lowpass_hz >= 0 && params.lowpass_hz < fs_hz / 2);
  if (params_.lowpass_hz > 0) {
    // Second-order Butterworth low-pass by the bilinear transform (causal, unity gain at DC).
    const double k = std::tan(std::numbers::pi * params_.lowpass_hz / fs_hz_);
    const double norm = 1.0 / (1.0 + std::numbers::sqrt2 * k + k * k);
    b0_ = k * k * norm;
    b1_ = 2 * b0_;
    b2_ = b0_;
    a1_ = 2 * (k * k - 1) * norm;
    a2_ = (1 - std::numbers::sqrt2 * k + k * k) * norm;
  }
  reset();
}

void factor_stream::reset() {
  hold_lx_ = mean_of(geometry_.x_m, 0, sensors_per_foot);
  hold_ly_ = mean_of(geometry_.y_m, 0, sensors_per_foot);
  hold_rx_ = mean_of(geometry_.x_m, sensors_per_foot, sensors_per_foot);
  hold_ry_ = mean_of(geometry_.y_m, sensors_per_foot, sensors_per_foot);
  hold_x_ = mean_of(geometry_.x_m, 0, sensor_count);
  hold_y_ = mean_of(geometry_.y_m, 0, sensor_count);
  for (auto& f : filters_) f = biquad{};
  if (params_.swing_zero_ratio > 0) zero_.emplace(params_.swing_zero_ratio, fs_hz_);
  have_previous_theta_ = false;
  restart_window();
  current_ = factor_values{};
}

std::optional<force_array> factor_stream::swing_zeros_n() const {
  if (!zero_) return std::nullopt;
  return zero_->zeros_n();
}

void factor_stream::restore_swing_zeros(const force_array& zeros_n) {
  if (zero_) zero_->restore(zeros_n);
}

void factor_stream::restart_window() {
  window_fill_ = 0;
  window_next_ = 0;
  window_sum_ = 0;
}

const factor_values& factor_stream::push(const force_array& raw_force_n, bool gap_before) {
  const force_array force_n = zero_ ? zero_->push(raw_force_n) : raw_force_n;
  const auto& x = geometry_.x_m;
  const auto& y = geometry_.y_m;
  double fl = 0, fr = 0, mlx = 0, mly = 0, mrx = 0, mry = 0;
  for (std::size_t i = 0; i < sensors_per_foot; ++i) {
    const double f = force_n[i];
    fl += f;
    mlx += f * x[i];
    mly += f * y[i];
  }
  for (std::size_t i = sensors_per_foot; i < sensor_count; ++i) {
    const double f = force_n[i];
    fr += f;
    mrx += f * x[i];
    mry += f * y[i];
  }
  const double total = fl + fr;
  // An unloaded foot has no COP: it keeps its last defined value (METHOD.md section 1).
  if (fl >= params_.contact_n) {
    hold_lx_ = mlx / fl;  // eq. 3
    hold_ly_ = mly / fl;  // eq. 5
  }
  if (fr >= params_.contact_n) {
    hold_rx_ = mrx / fr;  // eq. 4
    hold_ry_ = mry / fr;  // eq. 6
  }
  if (total >= params_.contact_n) {
    hold_x_ = (mlx + mrx) / total;  // eq. 1
    hold_y_ = (mly + mry) / total;  // eq. 2
  }

  factor_values& v = current_;
  v.grf_n = total;
  v.grf_l_n = fl;
  v.grf_r_n = fr;
  v.cop_x_m = hold_x_;
  v.cop_y_m = hold_y_;
  v.cop_lx_m = hold_lx_;
  v.cop_rx_m = hold_rx_;
  v.cop_ly_m = hold_ly_;
  v.cop_ry_m = hold_ry_;

  const bool restart = gap_before || !have_previous_theta_;
  if (params_.lowpass_hz > 0) {
    double* cops[6] = {&v.cop_x_m, &v.cop_y_m, &v.cop_lx_m, &v.cop_rx_m, &v.cop_ly_m, &v.cop_ry_m};
    for (std::size_t k = 0; k < filters_.size(); ++k) {
      biquad& q = filters_[k];
      const double in = *cops[k];
      if (restart || !q.primed) q = {in, in, in, in, true};  // start in steady state
      const double out = b0_ * in + b1_ * q.x1 + b2_ * q.x2 - a1_ * q.y1 - a2_ * q.y2;
      q.x2 = q.x1;
      q.x1 = in;
      q.y2 = q.y1;
      q.y1 = out;
      *cops[k] = out;
    }
  }

  // eq. 7: theta = atan((COP_RY - COP_LY) / L).
  v.cop_gradient_deg = std::atan((v.cop_ry_m - v.cop_ly_m) / geometry_.hip_width_m) * rad_to_deg;
  // eq. 8: 0 for the first sample and after a gap.
  v.cop_dot_deg_s = restart ? 0.0 : (v.cop_gradient_deg - previous_theta_deg_) * fs_hz_;
  previous_theta_deg_ = v.cop_gradient_deg;
  have_previous_theta_ = true;

  // eq. 13 (waveform length): sum of |COP_dot| over the last N samples, fewer after a restart.
  if (restart) restart_window();
  const std::size_t n = window_.size();
  const double a = std::abs(v.cop_dot_deg_s);
  if (window_fill_ == n)
    window_sum_ -= window_[window_next_];
  else
    ++window_fill_;
  window_[window_next_] = a;
  window_sum_ += a;
  window_next_ = (window_next_ + 1) % n;
  if (window_next_ == 0) {
    // Once per lap of the ring, re-add from scratch (oldest first) so the running sum never drifts.
    double s = 0;
    for (std::size_t k = 0; k < window_fill_; ++k) s += window_[k];
    window_sum_ = s;
  }
  v.cop_w_deg_s = window_sum_ > 0 ? window_sum_ : 0.0;
  return v;
}

std::vector<factor_values> compute_factors(const recording& rec, const factor_params& params) {
  assert(rec.header.height_m.has_value());
  factor_stream stream(make_sensor_geometry(*rec.header.height_m), rec.header.fs_hz, params);
  std::vector<factor_values> out;
  out.reserve(rec.samples.size());
  for (std::size_t i = 0; i < rec.samples.size(); ++i) {
    const bool gap = i > 0 && is_sample_gap(rec.samples[i - 1].t_s, rec.samples[i].t_s, rec.header.fs_hz);
    out.push_back(stream.push(rec.samples[i].force_n, gap));
  }
  return out;
}

}  // namespace insoled::core
