#include "core/classify/run_bridge.hpp"

#include <algorithm>

namespace insoled::core {

run_bridge::decision run_bridge::pop_advanced() {
  decision out = bridged_.front();
  if (out.s == state::walking && advance_ > 0) {
    // Does this walking run end, with standing, within advance_ samples?
    std::size_t k = 1;
    while (k < bridged_.size() && bridged_[k].s == state::walking) ++k;
    if (k <= advance_ && k < bridged_.size() && bridged_[k].s == state::standing) out.s = state::standing;
  }
  bridged_.pop_front();
  fill();
  if (finishing_ && pending_.empty() && bridged_.empty()) reset_bridge();
  return out;
}

run_bridge::decision run_bridge::pop_bridged() {
  const decision x = pending_.front();
  decision out = x;
  if (bridge_ > 1 && last_ && *last_ != x.s && *last_ != state::off_feet && x.s != state::off_feet) {
    // The run of x that starts here: shorter than the bridge, preceded (as released) and
    // followed by the other state for at least confirm_ samples?
    std::size_t k = 1;
    while (k < pending_.size() && pending_[k].s == x.s) ++k;
    const std::size_t need = std::max<std::size_t>(confirm_, 1);
    std::size_t back = k;
    while (back < pending_.size() && back - k < need && pending_[back].s == *last_) ++back;
    if (k < bridge_ && back - k >= need && last_run_ >= need) out.s = *last_;
  }
  pending_.pop_front();
  last_run_ = last_ && *last_ == out.s ? last_run_ + 1 : 1;
  last_ = out.s;
  return out;
}

void run_bridge::reset_bridge() {
  pending_.clear();
  bridged_.clear();
  last_.reset();
  last_run_ = 0;
  finishing_ = false;
}

void run_bridge::reset() {
  reset_bridge();
  veto_.reset();
  gate_.reset();
}

}  // namespace insoled::core
