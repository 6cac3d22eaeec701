#pragma once
// The third state, off feet (METHOD.md section 5): a load far below the wearer's standing load
// (sitting, lying, insoles not worn). Decided before standing/walking, from GRF alone.

#include <cstddef>
#include <vector>

namespace insoled::core {

struct off_feet_params {
  // The wearer's typical standing load: the median GRF (all ten forces) of reference-standing
  // samples in the training data, in N. 0 switches the rule off.
  double standing_load_n = 0;
  // Off feet iff the mean GRF over the last window_n samples < fraction * standing_load_n.
  // Walking carries on average about 0.75 of the standing load (one foot at a time, gaitpdb:
  // 1 / 1.35) and never much less over a second, while feet resting under a chair carry up to
  // about 0.4 of it and unworn insoles nothing: 0.5 over 1 s separates them. A per-sample rule
  // (window_n = 1) is what version-1 model files without the key mean.
  double fraction = 0.5;
  std::size_t window_n = 100;  // samples (1 s at 100 Hz); >= 1

  double threshold_n() const { return fraction * standing_load_n; }
};

// True when a single sample with total force `grf_n` (N) is below the threshold (the training
// filter; the streaming decision is off_feet_detector's).
inline bool is_off_feet(const off_feet_params& p, double grf_n) {
  return p.standing_load_n > 0 && grf_n < p.threshold_n();
}

// The streaming off-feet decision: the mean GRF over the last window_n samples (fewer after a
// reset) against the threshold. O(1) per sample. Not thread-safe.
class off_feet_detector {
 public:
  explicit off_feet_detector(const off_feet_params& p);
  bool push(double grf_n);
  void reset();

 private:
  off_feet_params p_;
  std::vector<double> ring_;
  std::size_t fill_ = 0, next_ = 0;
  double sum_ = 0;
};

}  // namespace insoled::core
