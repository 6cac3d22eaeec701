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
// Then, optionally, the stop advance: a run of walking that the bridge ends with standing loses
// its last `advance_samples` samples to the standing (a walking run no longer than that becomes
// standing whole). COP_W (eq. 13) sums the last N |COP_dot| and reads low-passed COPs, so it
// stays above COP_W.TH for a while after the COP has come to rest (the paper's stop delay of
// +139 / +193 ms, its section 4); at a start the same lag is offset by the COP moving before
// the trunk does, so only stops are moved. It holds every decision back advance_samples more.
// Runs that end at off feet or that the end of the input leaves open are not advanced.
//
// Last, optionally, the step veto (core/classify/step_veto.hpp): a standing run of at most
// `veto_samples` between two walking runs (the second one holding for confirm_samples), with a
// step in it, is walking from that step on. It holds back only the decisions of such a run (from
// its step on, while it is at most that long, and the walking that may confirm it), so
// lag_samples() stays the usual lag and those few wait up to max_hold_samples() more.
//
// After it, optionally, the step gate (core/classify/step_gate.hpp): a walking decision with no
// step within gate_back_samples before it or gate_ahead_samples after it is standing. It reads the
// steps of the input as they come in, so it holds nothing back while the usual lag is at least
// gate_ahead_samples (lag_samples() is the larger of the two).
//
// Not thread-safe; one instance per stream. The decisions are released in input order.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>

#include "core/classify/step_gate.hpp"
#include "core/classify/step_veto.hpp"
#include "core/recording/recording.hpp"

namespace insoled::core {

class run_bridge {
 public:
  // bridge_samples 0 or 1: no bridge (confirm_samples unused); advance_samples 0: no stop advance;
  // veto_samples 0: no step veto; gate_back_samples and gate_ahead_samples 0: no step gate; all
  // off: every decision is released at once, unchanged.
  explicit run_bridge(std::size_t bridge_samples = 0, std::size_t confirm_samples = 0, std::size_t advance_samples = 0,
                      std::size_t veto_samples = 0, std::size_t gate_back_samples = 0,
                      std::size_t gate_ahead_samples = 0)
      : bridge_(bridge_samples),
        confirm_(bridge_samples > 1 ? confirm_samples : 0),
        advance_(advance_samples),
        veto_(veto_samples, confirm_),
        gate_(gate_back_samples, gate_ahead_samples) {}

  // Takes the decision of the next sample; `step`: the feet the off-feet rule's step detector
  // found a step on at it (classification::step; the step veto and the step gate read it).
  void push(state s, std::uint8_t step = 0) {
    gate_.note(step);
    pending_.push_back({s, step});
    fill();
    pump();
  }
  // Whether the oldest pending decision is final: lag_samples() more have come in after it (and
  // the step veto does not hold it), or finish() was called and any are pending.
  bool ready() const { return gate_.ready(); }
  // Releases the oldest pending decision, bridged. REQUIRES: ready().
  state pop() { return gate_.pop(); }
  // No more input in this stream (a gap, the end): every pending decision becomes final (the open
  // run is kept, a held standing run stays standing). Once the last one is popped the bridge
  // starts a new stream, as after reset().
  // REQUIRES: no push() between finish() and popping the last pending decision.
  void finish() {
    finishing_ = true;
    fill();
    pump();
    if (pending_.empty() && bridged_.empty()) reset_bridge();  // nothing was pending
    veto_.finish();
    gate();
    gate_.finish();
  }
  // Forgets everything, pending decisions included (call after releasing them with finish()).
  void reset();

  // The usual lag; a standing run that the step veto holds waits up to max_hold_samples() more.
  std::size_t lag_samples() const {
    return std::max((bridge_ > 1 ? bridge_ - 1 + confirm_ : 0) + advance_, gate_.lag_samples());
  }
  std::size_t max_hold_samples() const { return veto_.max_hold_samples(); }
  std::size_t pending() const { return pending_.size() + bridged_.size() + veto_.pending() + gate_.pending(); }

 private:
  struct decision {
    state s;
    std::uint8_t step;
  };
  bool bridge_ready() const { return !pending_.empty() && (finishing_ || pending_.size() >= bridge_ + confirm_); }
  decision pop_bridged();
  // Moves the bridge's final decisions on to the stop advance, up to advance_ + 1 of them.
  void fill() {
    while (bridge_ready() && bridged_.size() <= advance_) bridged_.push_back(pop_bridged());
  }
  bool advanced_ready() const {
    return !bridged_.empty() && (bridged_.size() > advance_ || (finishing_ && pending_.empty()));
  }
  decision pop_advanced();
  // Moves the stop advance's final decisions on to the step veto, and its on to the step gate.
  void pump() {
    while (advanced_ready()) {
      const decision d = pop_advanced();
      veto_.push(d.s, d.step);
    }
    gate();
  }
  void gate() {
    while (veto_.ready()) gate_.push(veto_.pop());
  }
  void reset_bridge();

  std::size_t bridge_;
  std::size_t confirm_;
  std::size_t advance_;
  step_veto veto_;
  step_gate gate_;
  std::deque<decision> pending_;  // not yet bridged
  std::deque<decision> bridged_;  // bridged, waiting for the stop advance
  std::optional<state> last_;     // the last decision released in this stream
  std::size_t last_run_ = 0;      // how many decisions in a row were released as *last_
  bool finishing_ = false;
};

}  // namespace insoled::core
