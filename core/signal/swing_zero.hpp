#pragma once
// Each sensor's zero, learnt from the swings of walking and taken off its readings before any
// factor is computed. A foot in the air carries no load, so what its sensors read in a swing is
// their preload (the shoe pressing on the insole, an FSR's drift), which otherwise gives the swing
// foot a COP of its own (METHOD.md section 1: an unloaded foot has none) and lifts GRF: +1 N on
// every sensor turned real walking into standing for the ANN. With no preload the swing readings
// are 0 and nothing changes.
//
// A swing: the foot's force sum below `ratio` x the other foot's, with the other foot at least
// min_support_n, for between min_swing_s and max_swing_s (a step's swing; a weight shift held
// longer while standing teaches nothing). At its end each of the foot's sensors takes as its zero
// its smallest reading during the swing, at most max_zero_n; one below min_zero_n is noise, not a
// preload, and counts as 0 (so a clean insole's factors stay exactly METHOD.md's). The zeros
// start at 0.

#include <array>
#include <cstddef>

#include "core/insole/sensor_layout.hpp"

namespace insoled::core {

class swing_zero {
 public:
  static constexpr double min_support_n = 20;  // the other foot carries the wearer
  static constexpr double min_swing_s = 0.15;
  static constexpr double max_swing_s = 1.5;
  static constexpr double max_zero_n = 3;     // a preload, not a load
  static constexpr double min_zero_n = 0.25;  // below: noise

  // REQUIRES: 0 < ratio < 1, fs_hz > 0.
  swing_zero(double ratio, double fs_hz);

  // The readings `raw_n` (N, sensor order) less each sensor's zero, clamped at 0; then learns
  // from `raw_n`. O(1).
  force_array push(const force_array& raw_n);

  // Sensor k's zero in N (0 until a swing of its foot has ended).
  double zero_n(std::size_t k) const { return zero_n_[k]; }
  const force_array& zeros_n() const { return zero_n_; }
  // Sets every zero (a restart: what was learnt before it), each clamped to [0, max_zero_n];
  // a swing in progress is forgotten.
  void restore(const force_array& zeros_n);

 private:
  double ratio_;
  std::size_t min_run_, max_run_;
  force_array zero_n_{};
  force_array run_min_n_{};
  std::array<std::size_t, 2> run_{};  // samples of the current swing per foot (0: none)
};

}  // namespace insoled::core
