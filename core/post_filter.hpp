#pragma once
// An optional post-filter of a classifier's decisions (not in the paper): hysteresis on the walking
// probability and a minimum state duration. Both are causal, so every transition they keep comes
// at most (min_duration_samples - 1) samples later than the unfiltered one.

#include <cstddef>

#include "core/classifier.hpp"

namespace insoled::core {

struct post_filter_params {
  // Walking is entered at p >= 0.5 + hysteresis and left at p < 0.5 - hysteresis; in between the
  // previous state holds. 0 = the plain p >= 0.5 rule. In [0, 0.5).
  double hysteresis = 0;
  // A new state is taken only after it has been proposed for this many consecutive samples.
  // 1 = take every change at once.
  std::size_t min_duration_samples = 1;

  bool enabled() const { return hysteresis > 0 || min_duration_samples > 1; }
};

// Not thread-safe; one instance per stream.
class post_filter {
 public:
  explicit post_filter(const post_filter_params& p = {}) : params_(p) {}

  // Filters the standing/walking decision `raw` (off feet is passed through and resets nothing).
  classification apply(const classification& raw);
  void reset();
  const post_filter_params& params() const { return params_; }

 private:
  post_filter_params params_;
  bool have_state_ = false;
  state current_ = state::standing;
  state candidate_ = state::standing;
  std::size_t candidate_run_ = 0;
};

}  // namespace insoled::core
