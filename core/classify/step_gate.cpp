#include "core/classify/step_gate.hpp"

namespace insoled::core {

void step_gate::note(std::uint8_t step) {
  if (step != 0 && enabled()) steps_.push_back(noted_n_);
  ++noted_n_;
}

state step_gate::pop() {
  const std::uint64_t i = released_n_;
  state s = queue_.front();
  queue_.pop_front();
  ++released_n_;
  while (!steps_.empty() && steps_.front() + back_ < i) steps_.pop_front();  // before i - back_
  if (enabled() && s == state::walking && (steps_.empty() || steps_.front() > i + ahead_)) s = state::standing;
  if (finishing_ && queue_.empty()) reset();
  return s;
}

void step_gate::finish() {
  finishing_ = true;
  if (queue_.empty()) reset();
}

void step_gate::reset() {
  noted_n_ = released_n_ = 0;
  steps_.clear();
  queue_.clear();
  finishing_ = false;
}

}  // namespace insoled::core
