#include "core/classify/post_filter.hpp"

namespace insoled::core {

classification post_filter::apply(const classification& raw) {
  if (raw.state == state::off_feet) return raw;
  const double p = raw.walking_probability;
  state proposed;
  if (!have_state_) {
    proposed = p >= 0.5 ? state::walking : state::standing;
  } else if (current_ == state::standing) {
    proposed = p >= 0.5 + params_.hysteresis ? state::walking : state::standing;
  } else {
    proposed = p < 0.5 - params_.hysteresis ? state::standing : state::walking;
  }
  if (!have_state_) {
    have_state_ = true;
    current_ = proposed;
    candidate_ = proposed;
    candidate_run_ = 0;
  } else if (proposed == current_) {
    candidate_run_ = 0;
  } else {
    candidate_run_ = proposed == candidate_ ? candidate_run_ + 1 : 1;
    candidate_ = proposed;
    if (candidate_run_ >= params_.min_duration_samples) {
      current_ = proposed;
      candidate_run_ = 0;
    }
  }
  return {current_, p};
}

void post_filter::reset() {
  have_state_ = false;
  candidate_run_ = 0;
}

}  // namespace insoled::core
