#pragma once
// The last part of the post-filter (not in the paper; issue 13 part 3): a run of standing of at
// most `max_run_samples` between two runs of walking, in which a step occurs, is walking from
// that step on; the walking after it must hold for `confirm_samples` (the bridge's confirmation,
// run_bridge.hpp): at the end of a walk the classifier often says standing, then walking for a
// sample or two (the last weight shift), then standing for good, and vetoing the first standing
// from the last step on would move the stop late. A step is an event of the off-feet rule's step detector (core/classify/off_feet.hpp:
// a heel strike or a foot-off in single support, classification::step), so no second detector.
// Why: on real Parkinson's walking most of what the ANN calls standing is runs of 0.3-1.6 s with
// the feet stepping (stepping in place, the quick short steps of a turn, a sliding swing foot),
// longer than the bridge (run_bridge.hpp) joins; a settling stance at the end of a walk has no
// step, and a real stop between two walks takes longer than 2 s.
//
// Latency: a decision is released at once unless it belongs to a standing run that follows
// walking, holds a step at or before it and is still at most max_run_samples long; such a
// decision is held until the run ends (walking resumes for confirm_samples: released as walking;
// off feet, walking for less, or the end of the input: released as standing) or grows past
// max_run_samples (released as standing); the walking that may confirm it waits with it. So the
// usual lag does not grow; a held decision waits at most max_run_samples + confirm_samples more.
// Held runs released as standing keep their times: a stop is not moved.
//
// Not thread-safe; one instance per stream. Decisions are released in input order.

#include <cstddef>
#include <deque>
#include <optional>

#include "core/recording/recording.hpp"

namespace insoled::core {

class step_veto {
 public:
  // max_run_samples 0: off (every decision is released at once, unchanged); confirm_samples 0 is 1.
  explicit step_veto(std::size_t max_run_samples = 0, std::size_t confirm_samples = 1)
      : max_(max_run_samples), confirm_(confirm_samples > 0 ? confirm_samples : 1) {}

  // Takes the next decision; `step`: the step detector fired at that sample.
  void push(state s, bool step);
  bool ready() const { return final_n_ > 0; }
  // Releases the oldest decision. REQUIRES: ready().
  state pop();
  // No more input in this stream: every held decision is final (as standing), and the next push
  // starts a new stream (its first run has no walking before it).
  void finish();
  void reset();

  std::size_t max_run_samples() const { return max_; }
  // The longest a decision waits beyond its arrival (0 when off).
  std::size_t max_hold_samples() const { return max_ > 0 ? max_ + confirm_ : 0; }
  std::size_t pending() const { return queue_.size(); }

 private:
  void release_held() {
    final_n_ = queue_.size();
    holding_ = false;
    resume_n_ = 0;
  }
  // The walking after a held run has lasted confirm_: the run becomes walking, all is released.
  void confirm_if_due();
  void start_run(state s) {
    before_run_ = run_state_;
    run_state_ = s;
    run_n_ = 1;
  }

  std::size_t max_;
  std::size_t confirm_;
  std::deque<state> queue_;          // decisions not yet popped; the first final_n_ are final
  std::size_t final_n_ = 0;
  std::optional<state> before_run_;  // the state of the run before the current one
  std::optional<state> run_state_;   // the current run's state (as input)
  std::size_t run_n_ = 0;            // its length so far
  bool holding_ = false;             // a standing run after walking, with a step, is held
  std::size_t resume_n_ = 0;         // > 0: the walking after the held run, so far (held too)
};

}  // namespace insoled::core
