#include "core/classify/step_veto.hpp"

#include <cassert>

namespace insoled::core {

void step_veto::push(state s, std::uint8_t step) {
  queue_.push_back(s);
  if (max_ == 0) {
    ++final_n_;
    return;
  }
  const bool walking = s == state::walking;
  if (in_pause_) {
    ++pause_n_;
    if (step) {
      holding_ = true;
      ++pause_steps_;
      pause_feet_ |= step;
      since_step_n_ = 0;
    } else {
      ++since_step_n_;
    }
    if (s == state::off_feet) {
      end_pause();
    } else if (walking) {
      tail_stepped_ = tail_stepped_ || step != 0;
      if (++walk_n_ >= confirm_) {
        // The walk goes on: the pause is walking from its step on (the walking in it already is).
        if (holding_)
          for (std::size_t k = final_n_; k + walk_n_ < queue_.size(); ++k) queue_[k] = state::walking;
        const bool stepped = tail_stepped_;
        end_pause();
        walk_stepped_ = stepped;  // the walk after the pause began at its last walking run
      }
    } else {
      walk_n_ = 0;
      tail_stepped_ = false;
      if (pause_n_ > max_) {
        if (pause_steps_ >= stepping_steps && pause_feet_ == (step_left | step_right) &&
            since_step_n_ <= stepping_gap()) {
          // Still stepping at the limit: walking from its first step to its last; what came after
          // the last step starts a pause of its own, held, as the steps may go on.
          const std::size_t last = queue_.size() - 1 - since_step_n_;
          for (std::size_t k = final_n_; k <= last; ++k) queue_[k] = state::walking;
          final_n_ = last + 1;
          pause_n_ = since_step_n_;
          pause_steps_ = 0;
          pause_feet_ = 0;
          holding_ = pause_n_ > 0;
        } else {
          end_pause();  // longer than max_: a stop, kept as it was
        }
      }
    }
  } else if (walking) {
    walk_stepped_ = walk_stepped_ || step != 0;
  } else if (s == state::standing && last_walking_ && walk_stepped_) {
    final_n_ = queue_.size() - 1;  // all before it; this one is decided below
    in_pause_ = true;
    pause_n_ = 1;
    holding_ = step != 0;
    pause_steps_ = step ? 1 : 0;
    pause_feet_ = step;
    since_step_n_ = 0;
    walk_n_ = 0;
    walk_stepped_ = tail_stepped_ = false;
  } else {
    walk_stepped_ = false;
  }
  last_walking_ = walking;
  if (!holding_) final_n_ = queue_.size();
}

state step_veto::pop() {
  assert(ready());
  const state out = queue_.front();
  queue_.pop_front();
  --final_n_;
  return out;
}

void step_veto::finish() {
  end_pause();
  last_walking_ = false;
}

void step_veto::reset() {
  queue_.clear();
  finish();
  final_n_ = 0;
}

}  // namespace insoled::core
