#include "core/classify/step_veto.hpp"

#include <cassert>

namespace insoled::core {

void step_veto::push(state s, bool step) {
  if (max_ == 0) {
    queue_.push_back(s);
    ++final_n_;
    return;
  }
  if (run_state_ && *run_state_ == s) {
    ++run_n_;
  } else {
    // The run before ends here: a held standing run that walking ends is walking from its step.
    if (holding_ && s == state::walking)
      for (std::size_t k = final_n_; k < queue_.size(); ++k) queue_[k] = state::walking;
    holding_ = false;
    release_held();
    before_run_ = run_state_;
    run_state_ = s;
    run_n_ = 1;
  }
  const bool candidate = s == state::standing && before_run_ == state::walking && run_n_ <= max_;
  if (candidate && (holding_ || step)) {
    holding_ = true;
    queue_.push_back(s);  // held, from the step on
    return;
  }
  if (holding_) holding_ = false;  // longer than max_: a stop, released as standing
  queue_.push_back(s);
  release_held();
}

state step_veto::pop() {
  assert(ready());
  const state out = queue_.front();
  queue_.pop_front();
  --final_n_;
  return out;
}

void step_veto::finish() {
  release_held();
  holding_ = false;
  before_run_.reset();
  run_state_.reset();
  run_n_ = 0;
}

void step_veto::reset() {
  queue_.clear();
  final_n_ = 0;
  finish();
}

}  // namespace insoled::core
