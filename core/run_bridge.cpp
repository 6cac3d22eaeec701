#include "core/run_bridge.hpp"

#include <cassert>

namespace insoled::core {

state run_bridge::pop() {
  assert(ready());
  const state x = pending_.front();
  state out = x;
  if (bridge_ > 1 && last_ && *last_ != x && *last_ != state::off_feet && x != state::off_feet) {
    // The run of x that starts here: over within the pending decisions, followed by the state
    // before it, and shorter than the bridge?
    std::size_t k = 1;
    while (k < pending_.size() && pending_[k] == x) ++k;
    if (k < pending_.size() && k < bridge_ && pending_[k] == *last_) out = *last_;
  }
  pending_.pop_front();
  last_ = out;
  if (finishing_ && pending_.empty()) reset();
  return out;
}

void run_bridge::reset() {
  pending_.clear();
  last_.reset();
  finishing_ = false;
}

}  // namespace insoled::core
