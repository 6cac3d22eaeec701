#pragma once
// The bounded-lag part of the post-filter (not in the paper): a run of standing between two runs
// of walking, or of walking between two runs of standing, that is shorter than `bridge_samples`
// takes the state around it. A pause of a few tenths of a second inside a walk (a turn, a
// hesitation, a long double support) is walking by the labelling rule of PROTOCOL.md section 5,
// and a single weight shift inside quiet standing is standing; a classifier that sees 0.1 s of
// factors cannot tell either from the other state, a filter that sees the next half second can.
//
// Only where the state around it held for at least `confirm_samples` before it and comes back
// for at least as long after it: at the end of a walk the classifier often says standing, then
// walking for a few samples (the last weight shift), then standing for good, and at the start
// walking for a few samples (the anticipatory adjustments), standing, then walking for good;
// bridging the short standing run in either would move the transition.
//
// Every decision is released exactly bridge_samples - 1 + confirm_samples samples after its
// sample came in (a fixed lag, so the live state is that much late, but the decisions themselves
// are not shifted in time): the run that starts at the oldest pending sample is then either over
// (its length known, and what follows it seen for confirm_samples) or at least bridge_samples
// long. Runs next to off feet, and runs that the end of the input (finish) leaves open or
// unconfirmed, are kept as they are.
//
// Not thread-safe; one instance per stream. The decisions are released in input order.

#include <cstddef>
#include <deque>
#include <optional>

#include "core/recording.hpp"

namespace insoled::core {

class run_bridge {
 public:
  // bridge_samples 0 or 1: every decision is released at once, unchanged (confirm_samples unused).
  explicit run_bridge(std::size_t bridge_samples = 0, std::size_t confirm_samples = 0)
      : bridge_(bridge_samples), confirm_(bridge_samples > 1 ? confirm_samples : 0) {}

  // Takes the decision of the next sample.
  void push(state s) { pending_.push_back(s); }
  // Whether the oldest pending decision is final: bridge_samples + confirm_samples are pending,
  // or finish() was called and any are.
  bool ready() const { return !pending_.empty() && (finishing_ || pending_.size() >= bridge_ + confirm_); }
  // Releases the oldest pending decision, bridged. REQUIRES: ready().
  state pop();
  // No more input in this stream (a gap, the end): every pending decision becomes final (the open
  // run is kept). Once the last one is popped the bridge starts a new stream, as after reset().
  // REQUIRES: no push() between finish() and popping the last pending decision.
  void finish() { finishing_ = true; }
  // Forgets everything, pending decisions included (call after releasing them with finish()).
  void reset();

  std::size_t lag_samples() const { return bridge_ > 1 ? bridge_ - 1 + confirm_ : 0; }
  std::size_t pending() const { return pending_.size(); }

 private:
  std::size_t bridge_;
  std::size_t confirm_;
  std::deque<state> pending_;
  std::optional<state> last_;  // the last decision released in this stream
  std::size_t last_run_ = 0;   // how many decisions in a row were released as *last_
  bool finishing_ = false;
};

}  // namespace insoled::core
