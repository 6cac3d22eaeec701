#pragma once
// The last part of the post-filter (not in the paper; issue 13 part 3): a pause of at most
// `max_run_samples` inside a walk, in which a step occurs, is walking from that step on. A pause
// starts at a standing decision that follows walking and ends where walking comes back for
// `confirm_samples` (the bridge's confirmation, run_bridge.hpp); walking for less inside it is
// part of the pause. A step is an event of the off-feet rule's step detector
// (core/classify/off_feet.hpp: a heel strike or a foot-off in single support,
// classification::step), so there is no second detector.
//
// A pause is inside a walk only where the walking before it (since the last pause, or since the
// last standing or off feet) held a step: at the start of a stream (a recording, the link back)
// the classifier may call a foot being put down walking, and the standing after it is no pause.
//
// Why: on real Parkinson's walking most of what the ANN calls standing lies in runs of 0.3-1.6 s
// with the feet stepping (stepping in place, the quick short steps of a turn, a sliding swing
// foot), longer than the bridge joins, often broken by a few samples of walking; a real stop
// between two walks (the last step, settling, the first step) takes longer than 2 s. Why the
// confirmation: at the end of a walk the classifier often says standing from the last step on,
// then walking for a sample or two (the last weight shift), then standing for good; that blip is
// not the walk resuming, and taking it for one would move the stop late.
//
// A pause that reaches max_run_samples while the feet still step (at least stepping_steps steps
// in it, of both feet, the last within stepping_gap() of its end) is stepping in place, not a
// stop: walking
// from its first step to its last, and what follows the last step is a pause of its own (so a
// freezing-like spell of stepping in place is walking for as long as the steps go on, whether
// or not the classifier's walking comes back). A stop brings at most two steps (the trailing
// foot's foot-off and heel strike), and by the limit its feet have been still for a while; a
// stand on one loaded foot, the other's load hovering about the detector's thresholds, gives
// steps of that one foot only.
//
// Latency: a decision is released at once unless it lies in a pause, at or after a step in it,
// while the pause is at most max_run_samples long; such a decision is held until the pause ends:
// walking confirmed (released as walking), the pause growing past max_run_samples, off feet or
// the end of the input (released as they were). So the usual lag does not grow; a held decision
// waits at most max_run_samples + confirm_samples more. Pauses released as they were keep their
// times: a stop is not moved.
//
// Not thread-safe; one instance per stream. Decisions are released in input order.

#include <cstddef>
#include <cstdint>
#include <deque>

#include "core/classify/off_feet.hpp"
#include "core/recording/recording.hpp"

namespace insoled::core {

class step_veto {
 public:
  // max_run_samples 0: off (every decision is released at once, unchanged); confirm_samples 0 is 1.
  explicit step_veto(std::size_t max_run_samples = 0, std::size_t confirm_samples = 1)
      : max_(max_run_samples), confirm_(confirm_samples > 0 ? confirm_samples : 1) {}

  // Takes the next decision; `step`: the feet the step detector found a step on at that sample
  // (step_left | step_right of off_feet.hpp; 0: none).
  void push(state s, std::uint8_t step);
  bool ready() const { return final_n_ > 0; }
  // Releases the oldest decision. REQUIRES: ready().
  state pop();
  // No more input in this stream: every held decision is final, as it was, and the next push
  // starts a new stream (its first run has no walking before it).
  void finish();
  void reset();

  // The longest a decision waits beyond its arrival (0 when off).
  std::size_t max_hold_samples() const { return max_ > 0 ? max_ + confirm_ : 0; }
  // Still stepping at the limit: this many steps in the pause, the last at most stepping_gap()
  // decisions before its end (a quarter of the limit: 0.5 s at 2 s).
  static constexpr std::size_t stepping_steps = 3;
  std::size_t stepping_gap() const { return max_ / 4; }
  std::size_t pending() const { return queue_.size(); }

 private:
  // Ends the pause; every decision so far is final.
  void end_pause() {
    final_n_ = queue_.size();
    in_pause_ = holding_ = walk_stepped_ = tail_stepped_ = false;
    pause_n_ = walk_n_ = pause_steps_ = since_step_n_ = 0;
    pause_feet_ = 0;
  }

  std::size_t max_;
  std::size_t confirm_;
  std::deque<state> queue_;  // decisions not yet popped; the first final_n_ are final
  std::size_t final_n_ = 0;
  bool last_walking_ = false;  // the last decision pushed was walking
  bool in_pause_ = false;
  bool holding_ = false;          // a step came in this pause: held from it on
  std::size_t pause_n_ = 0;       // the pause's length so far, the walking at its end included
  std::size_t walk_n_ = 0;        // the walking at its end (0: the last decision was standing)
  std::size_t pause_steps_ = 0;   // steps in the pause
  std::uint8_t pause_feet_ = 0;   // the feet they were of
  std::size_t since_step_n_ = 0;  // decisions of the pause since its last step (0: the last one was)
  bool tail_stepped_ = false;     // a step in that walking
  bool walk_stepped_ = false;     // outside a pause: a step in the walking since the last pause or stand
};

}  // namespace insoled::core
