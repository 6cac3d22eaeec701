#pragma once
// The third state, off feet (METHOD.md section 5): a load far below the wearer's standing load
// (sitting, lying, insoles not worn). Decided before standing/walking, from GRF alone.

#include <cstddef>
#include <vector>

namespace insoled::core {

struct off_feet_params {
  // The typical standing load of the training cohort: the median GRF (all ten forces) of
  // reference-standing samples in the training data, in N. 0 switches the rule off.
  double standing_load_n = 0;
  // Off feet iff the mean GRF over the last window_n samples < fraction * the reference load.
  // Walking carries on average about 0.75 of the standing load (one foot at a time, gaitpdb:
  // 1 / 1.35) and never much less over a second, while feet resting under a chair carry up to
  // about 0.4 of it and unworn insoles nothing: 0.5 over 1 s separates them. A per-sample rule
  // (window_n = 1) is what version-1 model files without the key mean.
  double fraction = 0.5;
  std::size_t window_n = 100;  // samples (1 s at 100 Hz); >= 1
  // The reference load is the wearer's own, learnt while the stream runs, when this is > 0 (0:
  // standing_load_n throughout, as in model files without the key). FSRs carry a different share
  // of each wearer's weight (PROTOCOL.md section 4: 50-100 N in quiet standing), so a cohort's
  // load misjudges a light wearer's walking (0.75 x 50 N < 0.5 x 78 N) and a heavy wearer's
  // sitting. The stream is cut into blocks of window_n samples; a block counts as on the feet
  // when its mean load reaches the current threshold or the method calls most of its samples
  // walking. The reference is the learn_quantile of the means of the last learn_blocks such
  // blocks, clamped to [learn_min_share, learn_max_share] x standing_load_n, and
  // standing_load_n until learn_min_blocks blocks are in.
  std::size_t learn_blocks = 0;

  static constexpr double learn_quantile = 0.8;  // high: the top of the on-feet loads is standing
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

// The streaming off-feet decision: the mean GRF over the last window_n samples (fewer after a
// reset) against fraction x the reference load (the cohort's, or the wearer's as learnt, see
// off_feet_params::learn_blocks). O(1) per sample, plus a partial sort of at most learn_blocks
// values once per block. Not thread-safe.
class off_feet_detector {
 public:
  explicit off_feet_detector(const off_feet_params& p);
  // Decides the sample with total force `grf_n` (N); `method_walking`: whether the method, before
  // any post-filter, calls it walking (evidence, for learning, that the wearer is on their feet).
  bool push(double grf_n, bool method_walking);
  // Restarts the window (a gap); keeps what was learnt, which is the wearer's, not the stream's.
  void reset();
  double reference_load_n() const { return reference_n_; }

 private:
  void end_block();

  off_feet_params p_;
  std::vector<double> ring_;
  std::size_t fill_ = 0, next_ = 0;
  double sum_ = 0;
  double reference_n_;
  // Learning: the block being filled, and the means of the last on-feet blocks (a ring).
  std::size_t block_n_ = 0, block_walking_n_ = 0;
  double block_sum_ = 0;
  std::vector<double> learnt_, scratch_;
  std::size_t learnt_next_ = 0;
};

}  // namespace insoled::core
