#pragma once
// Averages the 100 Hz classified samples down to the live stream's rate: each output covers one
// interval of 1/rate_hz (aligned to multiples of it in sample time) and is the mean of the
// samples in it, not a pick. One output per interval, with increasing times, whatever the phase
// of the samples against the intervals' grid. Pure; one instance per stream, fed in time order.

#include <array>
#include <cstddef>
#include <optional>

#include "core/classify/sample_pipeline.hpp"
#include "core/insole/sensor_layout.hpp"
#include "core/recording/recording.hpp"

namespace insoled::server::http {

struct stream_sample {
  double t_s = 0;               // the end of the interval (host time, s since the epoch)
  std::size_t samples = 0;      // averaged
  core::force_array force_n{};  // mean per sensor
  double grf_n = 0, grf_l_n = 0, grf_r_n = 0;
  double cop_x_m = 0, cop_y_m = 0, cop_lx_m = 0, cop_ly_m = 0, cop_rx_m = 0, cop_ry_m = 0;
  core::state st = core::state::standing;  // of the interval's last sample
  double probability = 0;                  // the last sample's confidence in st
  double walking_probability = 0;          // mean
};

class sample_decimator {
 public:
  // REQUIRES: rate_hz > 0, sample_period_s > 0.
  sample_decimator(double rate_hz, double sample_period_s);

  // Adds a sample; returns the interval it completes: the previous one when s lies beyond it, or
  // its own when s is the interval's last expected sample.
  std::optional<stream_sample> push(const core::pipeline_sample& s);

 private:
  std::optional<stream_sample> take();

  double period_s_, sample_period_s_;
  std::optional<long long> bucket_;    // index of the open interval
  std::optional<long long> returned_;  // index of the last interval returned
  stream_sample sum_;
};

}  // namespace insoled::server::http
