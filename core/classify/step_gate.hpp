#pragma once
// The post-filter's step gate (not in the paper; issue 13 part 2): walking needs steps. A walking
// decision with no step of the off-feet rule's step detector (core/classify/off_feet.hpp: a heel
// strike or a foot-off in single support, classification::step) within back_samples before it or
// ahead_samples after it is standing. The counterpart of the step veto (step_veto.hpp: a pause
// with steps in it is walking): the same detector, so there is no second one.
//
// Why: a hemiparetic patient may stand for seconds with the affected foot carrying a quarter of
// the load or less, steady (a simulated hemiparetic stand: 52 N and 18 N). Per 0.1 s of
// factors that is a foot in swing, and the ANN calls the stand walking, seconds at a time; no
// foot has been lifted and put down again, so the detector finds no step. Walking has one every
// 0.3-0.8 s (each foot's foot-off and heel strike, patients' strides of 1-1.6 s included); a walk's
// first samples come before its first foot-off (the trunk moves first: PROTOCOL.md section 5),
// which the look-ahead covers, and its last after its last heel strike, which the look-back does.
//
// Latency: a decision is final once the steps of the ahead_samples after it are known, i.e. once
// ahead_samples more samples have come in. In the run bridge it acts on the decisions the step
// veto releases, whose lag already exceeds that (0.69 s against 0.5 s in the default models), so it
// holds nothing back there; alone, every decision waits ahead_samples.
//
// Not thread-safe; one instance per stream. Decisions are released in input order.

#include <cstddef>
#include <cstdint>
#include <deque>

#include "core/recording/recording.hpp"

namespace insoled::core {

class step_gate {
 public:
  // Both 0: off (every decision is released as soon as it is pushed, unchanged).
  explicit step_gate(std::size_t back_samples = 0, std::size_t ahead_samples = 0)
      : back_(back_samples), ahead_(ahead_samples) {}

  bool enabled() const { return back_ > 0 || ahead_ > 0; }
  // The step mask of the next input sample (step_left | step_right; 0: none). Every input sample
  // is noted, in order, before or after its decision is pushed.
  void note(std::uint8_t step);
  // The decision of the next sample in input order (the n-th pushed is the n-th noted).
  void push(state s) { queue_.push_back(s); }
  // Whether the oldest pushed decision is final: the steps of the ahead_samples after it are
  // known, or finish() was called.
  bool ready() const { return !queue_.empty() && (finishing_ || released_n_ + ahead_ < noted_n_); }
  // Releases the oldest decision, gated. REQUIRES: ready().
  state pop();
  // No more input in this stream: every pushed decision is final (gated by the steps known), and
  // once the last is popped the next note starts a new stream.
  void finish();
  void reset();

  std::size_t lag_samples() const { return enabled() ? ahead_ : 0; }
  std::size_t pending() const { return queue_.size(); }

 private:
  std::size_t back_, ahead_;
  std::uint64_t noted_n_ = 0;        // samples noted in this stream
  std::uint64_t released_n_ = 0;     // decisions popped in this stream: the next is this sample's
  std::deque<std::uint64_t> steps_;  // the samples with a step, from released_n_ - back_ on
  std::deque<state> queue_;          // decisions pushed, not yet popped
  bool finishing_ = false;
};

}  // namespace insoled::core
