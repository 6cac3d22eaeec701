#include "server/http/sample_decimator.hpp"

#include <cmath>

namespace insoled::server::http {

sample_decimator::sample_decimator(double rate_hz, double sample_period_s)
    : period_s_(1 / rate_hz), sample_period_s_(sample_period_s) {}

std::optional<stream_sample> sample_decimator::take() {
  if (!bucket_ || sum_.samples == 0) return std::nullopt;
  stream_sample out = sum_;
  const double n = static_cast<double>(out.samples);
  for (auto& f : out.force_n) f /= n;
  for (double* v : {&out.grf_n, &out.grf_l_n, &out.grf_r_n, &out.cop_x_m, &out.cop_y_m, &out.cop_lx_m, &out.cop_ly_m,
                    &out.cop_rx_m, &out.cop_ry_m, &out.walking_probability})
    *v /= n;
  out.t_s = static_cast<double>(*bucket_ + 1) * period_s_;
  returned_ = bucket_;
  sum_ = {};
  bucket_.reset();
  return out;
}

std::optional<stream_sample> sample_decimator::push(const core::pipeline_sample& s) {
  const double t = s.sample.t_s;
  auto bucket = static_cast<long long>(std::floor(t / period_s_));
  // A sample of an interval already returned (it came after the one expected to be its last, by
  // jitter) is averaged into the next interval: one message per interval, times increasing.
  if (returned_ && bucket <= *returned_) bucket = *returned_ + 1;
  std::optional<stream_sample> done;
  if (bucket_ && *bucket_ != bucket) done = take();
  bucket_ = bucket;
  ++sum_.samples;
  for (std::size_t i = 0; i < sum_.force_n.size(); ++i) sum_.force_n[i] += s.force_n[i];
  const auto& f = s.factors;
  sum_.grf_n += f.grf_n;
  sum_.grf_l_n += f.grf_l_n;
  sum_.grf_r_n += f.grf_r_n;
  sum_.cop_x_m += f.cop_x_m;
  sum_.cop_y_m += f.cop_y_m;
  sum_.cop_lx_m += f.cop_lx_m;
  sum_.cop_ly_m += f.cop_ly_m;
  sum_.cop_rx_m += f.cop_rx_m;
  sum_.cop_ry_m += f.cop_ry_m;
  sum_.walking_probability += s.walking_probability;
  sum_.st = s.sample.st;
  sum_.probability = s.sample.confidence;
  // s is the interval's last expected sample when the next one (a period later) falls at or beyond
  // its end: a window one sample period wide, which exactly one of a regular stream's samples
  // enters, whatever their phase (1 µs of slack for the rounding of times since the epoch).
  constexpr double slack_s = 1e-6;
  if (!done && t + sample_period_s_ >= static_cast<double>(bucket + 1) * period_s_ - slack_s) done = take();
  return done;
}

}  // namespace insoled::server::http
