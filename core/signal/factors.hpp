#pragma once
// The factors of METHOD.md section 1, one set per sample, computed by one streaming engine that
// serves the daemon (sample by sample) and training/evaluation (whole recordings) alike.

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "core/insole/sensor_layout.hpp"
#include "core/recording/recording.hpp"
#include "core/signal/swing_zero.hpp"

namespace insoled::core {

struct factor_params {
  std::size_t window_n = 10;  // COP_W window N in samples (eq. 13); >= 1
  double contact_n = 2.0;     // below this force sum a foot (or both) has no COP of its own
  double lowpass_hz = 0;      // cut-off of the optional causal COP low-pass filter; 0 = off
  // > 0: each sensor's preload is learnt from the swings of walking and taken off its readings
  // before the factors (core/signal/swing_zero.hpp, swing: a foot below this share of the other's load).
  // 0 = off, the readings as they come (METHOD.md).
  double swing_zero_ratio = 0;

  bool operator==(const factor_params&) const = default;
};

struct factor_values {
  double grf_n = 0;             // GRF: all ten forces
  double grf_l_n = 0;           // GRF_L: left five
  double grf_r_n = 0;           // GRF_R: right five
  double cop_x_m = 0;           // eq. 1
  double cop_y_m = 0;           // eq. 2
  double cop_lx_m = 0;          // eq. 3
  double cop_rx_m = 0;          // eq. 4
  double cop_ly_m = 0;          // eq. 5
  double cop_ry_m = 0;          // eq. 6
  double cop_gradient_deg = 0;  // eq. 7, theta in (-90, 90]
  double cop_dot_deg_s = 0;     // eq. 8
  double cop_w_deg_s = 0;       // eq. 13, sum of |COP_dot| over the last N samples
};

// The ten ANN inputs of METHOD.md section 3, in this order.
inline constexpr std::size_t ann_input_count = 10;
std::array<double, ann_input_count> ann_inputs(const factor_values& f);
// Their names, as the paper writes them, in the same order.
inline constexpr std::array<std::string_view, ann_input_count> ann_input_names = {
    "GRF", "COP_X", "COP_Y", "COP_LX", "COP_RX", "COP_LY", "COP_RY", "COP_gradient", "COP_dot", "COP_W"};

// True when two consecutive sample times are further apart than 1.5 sample periods: a lost
// sample, which restarts COP_dot and the COP_W window (METHOD.md section 1).
bool is_sample_gap(double previous_t_s, double t_s, double fs_hz);

// Streaming factors, O(1) per sample. Not thread-safe; one instance per stream.
class factor_stream {
 public:
  // REQUIRES: fs_hz > 0, params.window_n >= 1, params.lowpass_hz < fs_hz / 2.
  factor_stream(const sensor_geometry& geometry, double fs_hz, const factor_params& params = {});

  // Adds the next sample (with swing_zero_ratio > 0 less the learnt zeros: grf_n and the COPs are
  // of the corrected forces). `gap_before` says samples were lost just before it. The reference is
  // valid until the next call.
  const factor_values& push(const force_array& force_n, bool gap_before = false);

  // Forgets everything, as for a new recording.
  void reset();

  const factor_params& params() const { return params_; }

  // The learnt swing zeros (core/signal/swing_zero.hpp), nullopt when swing_zero_ratio is 0;
  // restore_swing_zeros sets them (ignored when it is 0). reset() forgets them.
  std::optional<force_array> swing_zeros_n() const;
  void restore_swing_zeros(const force_array& zeros_n);

 private:
  void restart_window();

  sensor_geometry geometry_;
  double fs_hz_;
  factor_params params_;
  // COP hold state: last defined COP per foot and combined (x, y); initialised to sensor means.
  double hold_lx_, hold_ly_, hold_rx_, hold_ry_, hold_x_, hold_y_;
  // Optional second-order low-pass state, one biquad per COP coordinate.
  struct biquad {
    double x1 = 0, x2 = 0, y1 = 0, y2 = 0;
    bool primed = false;
  };
  std::array<biquad, 6> filters_{};
  double b0_ = 1, b1_ = 0, b2_ = 0, a1_ = 0, a2_ = 0;
  bool have_previous_theta_ = false;
  double previous_theta_deg_ = 0;
  std::optional<swing_zero> zero_;  // set when params.swing_zero_ratio > 0
  std::vector<double> window_;      // ring of the last N |COP_dot|
  std::size_t window_fill_ = 0, window_next_ = 0;
  double window_sum_ = 0;
  factor_values current_{};
};

// The factors of every sample of a recording, in order; gaps found by is_sample_gap.
// REQUIRES: rec.header.height_m is set (the caller reports a missing height).
std::vector<factor_values> compute_factors(const recording& rec, const factor_params& params = {});

}  // namespace insoled::core
