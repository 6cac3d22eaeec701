#pragma once
// Heel strikes of one foot (METHOD.md section 5): the foot's force sum rising through GRF_TH
// after a swing (below GRF_TH) of at least min_swing_s.

namespace insoled::core {

class step_detector {
 public:
  // REQUIRES: min_swing_s >= 0.
  explicit step_detector(double min_swing_s) : min_swing_s_(min_swing_s) {}

  // One sample at host time t_s (increasing). Returns true when this sample is a heel strike.
  // A threshold <= 0 disables detection for the sample.
  bool push(double t_s, double force_n, double grf_th_n) {
    if (grf_th_n <= 0) return false;
    if (force_n < grf_th_n) {
      if (!in_swing_) {
        in_swing_ = true;
        swing_start_t_s_ = t_s;
      }
      return false;
    }
    const bool strike = in_swing_ && t_s - swing_start_t_s_ >= min_swing_s_;
    in_swing_ = false;
    return strike;
  }

  // After a data hole nothing is known about the swing in progress.
  void reset() { in_swing_ = false; }

 private:
  double min_swing_s_;
  bool in_swing_ = false;
  double swing_start_t_s_ = 0;
};

}  // namespace insoled::core
