#include "core/classify/step_veto.hpp"

#include <cassert>

namespace insoled::core {

void step_veto::confirm_if_due() {
  if (resume_n_ < confirm_) return;
  // The held standing decisions are those before the resume_n_ walking ones.
  for (std::size_t k = final_n_; k + resume_n_ < queue_.size(); ++k) queue_[k] = state::walking;
  release_held();
}

void step_veto::push(state s, bool step) {
  if (max_ == 0) {
    queue_.push_back(s);
    ++final_n_;
    return;
  }
  if (resume_n_ > 0) {
    if (s == state::walking) {  // the walking after a held standing run
      queue_.push_back(s);
      ++run_n_;
      ++resume_n_;
      confirm_if_due();
      return;
    }
    release_held();  // walking for less than the confirmation: the held run stays standing
  }
  if (run_state_ && *run_state_ == s) {
    ++run_n_;
  } else {
    if (holding_ && s == state::walking) {  // a held standing run ends with walking: confirm it
      start_run(s);
      queue_.push_back(s);
      resume_n_ = 1;
      confirm_if_due();
      return;
    }
    release_held();  // a held run that off feet ends stays standing
    start_run(s);
  }
  const bool candidate = s == state::standing && before_run_ == state::walking && run_n_ <= max_;
  if (candidate && (holding_ || step)) {
    holding_ = true;
    queue_.push_back(s);  // held, from the step on
    return;
  }
  queue_.push_back(s);
  release_held();  // longer than max_ (a stop), or no step: as it is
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
