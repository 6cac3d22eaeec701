#pragma once
// The third state, off feet (METHOD.md section 5): sitting, lying, insoles not worn. Decided
// before standing/walking, from the two feet's force sums: both feet light (the mean load over a
// second far below the wearer's standing load) and, unless the model's file predates it, no
// stepping for a while (no foot loading up to weight bearing after it was unloaded, i.e. no heel
// strike), so that a walk on an insole that reads low never becomes off feet.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace insoled::core {

// The bits of a step mask (off_feet_detector::stepped, classification::step).
inline constexpr std::uint8_t step_left = 1, step_right = 2;

struct off_feet_params {
  // The typical standing load of the training cohort: the median GRF (all ten forces) of
  // reference-standing samples in the training data, in N. 0 switches the rule off.
  double standing_load_n = 0;
  // Light iff the mean GRF over the last window_n samples < fraction * the reference load.
  // Walking carries on average about 0.75 of the standing load (one foot at a time, gaitpdb:
  // 1 / 1.35), feet resting under a chair up to about 0.4 of it and unworn insoles nothing: 0.5
  // over 1 s separates them on an insole that reads its loads fully. A per-sample rule
  // (window_n = 1) is what version-1 model files without the key mean.
  double fraction = 0.5;
  std::size_t window_n = 100;  // samples (1 s at 100 Hz); >= 1
  // > 0: off feet also needs this many samples without a step (and as many since the stream
  // started or resumed), a step being a foot's sum rising from below step_low_share to above
  // step_high_share of the reference load (a heel strike after a swing), or falling from above
  // the one to below the other (a foot-off), each with the other foot above step_support_share
  // (single support; sitting down unloads both feet together, feet resting under a chair are
  // both light) and after the foot held its previous state for step_min_hold_n samples. Walking has one every
  // 0.5-1.2 s; sitting, lying and unworn insoles none (feet resting under a chair carry a few
  // per cent of the standing load each, crossing the legs lifts one foot to nothing and puts it
  // back as lightly). An insole that reads low in the first strides (their load under the midfoot,
  // between the five sensors) takes a walk's 1 s mean down to 40 % of standing, but its stance
  // foot still carries a third of it. 0: the mean-load rule alone (model files without the key).
  std::size_t stepping_hold_n = 0;
  static constexpr double step_low_share = 0.08;      // foot unloaded: swing or lifted
  static constexpr double step_high_share = 0.15;     // foot weight-bearing (standing: about 0.5 each)
  static constexpr double step_support_share = 0.25;  // the other foot, carrying the wearer
  static constexpr std::size_t step_min_hold_n = 10;  // a swing or stance lasts at least 0.1 s

  // The reference load is the wearer's own, learnt while the stream runs, when this is > 0 (0:
  // standing_load_n throughout, as in model files without the key). FSRs carry a different share
  // of each wearer's weight (PROTOCOL.md section 4: 50-100 N in quiet standing), so a cohort's
  // load misjudges a light wearer's walking (0.75 x 50 N < 0.5 x 78 N) and a heavy wearer's
  // sitting. The stream is cut into blocks of window_n samples; a block counts as on the feet
  // when its mean load reaches the current threshold or the method calls most of its samples
  // walking; with stepping_hold_n > 0 instead when its mean reaches learn_standing_share of the
  // reference or a step falls in it while the method calls most of it walking. The reference is the learn_quantile of
  // the means of the last learn_blocks such blocks, clamped to [learn_min_share,
  // learn_max_share] x standing_load_n, and standing_load_n until learn_min_blocks blocks are in.
  std::size_t learn_blocks = 0;

  static constexpr double learn_standing_share = 0.6;  // with stepping_hold_n: a standing block
  static constexpr double learn_quantile = 0.8;        // high: the top of the on-feet loads is standing
  static constexpr double learn_min_share = 0.5;
  static constexpr double learn_max_share = 2.0;
  static constexpr std::size_t learn_min_blocks = 2;

  double threshold_n() const { return fraction * standing_load_n; }
};

// True when a single sample with total force `grf_n` (N) is below the cohort's threshold (the
// training filter; the streaming decision is off_feet_detector's).
inline bool is_off_feet(const off_feet_params& p, double grf_n) {
  return p.standing_load_n > 0 && grf_n < p.threshold_n();
}

// What the detector has learnt about the wearer (not about the stream): kept across a restart
// of the daemon (server/daemon), restored with off_feet_detector::restore.
struct off_feet_learnt {
  std::vector<double> block_means_n;  // the on-feet block means, oldest first

  bool operator==(const off_feet_learnt&) const = default;
};

// The streaming off-feet decision (see off_feet_params). O(1) per sample, plus a partial sort of
// at most learn_blocks values once per block. Not thread-safe.
class off_feet_detector {
 public:
  explicit off_feet_detector(const off_feet_params& p);
  // Decides the sample whose feet carry `left_n` and `right_n` (N, each foot's five forces);
  // `method_walking`: whether the method, before any post-filter, calls it walking (evidence, for
  // learning, that the wearer is on their feet).
  bool push(double left_n, double right_n, bool method_walking);
  // Restarts the window (a gap); keeps what was learnt, which is the wearer's, not the stream's.
  // The stepping hold restarts too, unless the last sample was off feet (a gap while seated).
  void reset();
  double reference_load_n() const { return reference_n_; }
  // The feet on which the last push() found a step (a heel strike or a foot-off in single
  // support; step_left | step_right, 0: none; always 0 with stepping_hold_n 0).
  std::uint8_t stepped() const { return stepped_; }

  off_feet_learnt learnt() const;
  // Replaces what was learnt (the last learn_blocks of `l`) and recomputes the reference.
  void restore(const off_feet_learnt& l);

 private:
  void end_block();
  void update_reference();

  off_feet_params p_;
  std::vector<double> ring_;
  std::size_t fill_ = 0, next_ = 0;
  double sum_ = 0;
  double reference_n_;
  // Stepping: per foot, whether it has been unloaded since it last bore weight; samples since
  // the last step (or the start), capped at stepping_hold_n.
  bool armed_[2] = {false, false};
  bool loaded_[2] = {false, false};  // bore weight since it was last unloaded
  std::size_t held_n_[2] = {0, 0};   // samples since the foot last changed between the two
  std::size_t quiet_n_ = 0;
  bool last_off_ = false;
  std::uint8_t stepped_ = 0;
  // Learning: the block being filled, and the means of the last on-feet blocks (a ring).
  std::size_t block_n_ = 0, block_walking_n_ = 0;
  bool block_stepped_ = false;
  double block_sum_ = 0;
  std::vector<double> learnt_, scratch_;
  std::size_t learnt_next_ = 0;
};

}  // namespace insoled::core
