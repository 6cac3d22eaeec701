#include "core/classify/run_bridge.hpp"

#include <algorithm>
#include <cassert>

namespace insoled::core {

state run_bridge::pop() {
  assert(ready());
  state out = bridged_.front();
  if (out == state::walking && advance_ > 0) {
    // Does this walking run end, with standing, within advance_ samples?
    std::size_t k = 1;
    while (k < bridged_.size() && bridged_[k] == state::walking) ++k;
    if (k <= advance_ && k < bridged_.size() && bridged_[k] == state::standing) out = state::standing;
  }
  bridged_.pop_front();
  fill();
  if (finishing_ && pending_.empty() && bridged_.empty()) reset();
  return out;
}

state run_bridge::pop_bridged() {
  const state x = pending_.front();
  state out = x;
  if (bridge_ > 1 && last_ && *last_ != x && *last_ != state::off_feet && x != state::off_feet) {
    // The run of x that starts here: shorter than the bridge, preceded (as released) and
    // followed by the other state for at least confirm_ samples?
    std::size_t k = 1;
    while (k < pending_.size() && pending_[k] == x) ++k;
    const std::size_t need = std::max<std::size_t>(confirm_, 1);
    std::size_t back = k;
    while (back < pending_.size() && back - k < need && pending_[back] == *last_) ++back;
    if (k < bridge_ && back - k >= need && last_run_ >= need) out = *last_;
  }
  pending_.pop_front();
  last_run_ = last_ && *last_ == out ? last_run_ + 1 : 1;
  last_ = out;
  return out;
}

void run_bridge::reset() {
  pending_.clear();
  bridged_.clear();
  last_.reset();
  last_run_ = 0;
  finishing_ = false;
}

}  // namespace insoled::core
