#pragma once
// An optional post-filter of a classifier's decisions (not in the paper): hysteresis on the walking
// probability and a minimum state duration, both causal, so every transition they keep comes at
// most (min_duration_samples - 1) samples later than the unfiltered one; then a bridge over short
// runs (core/classify/run_bridge.hpp), which does not shift transitions but releases every decision
// bridge_samples - 1 samples late, the optional stop advance, which moves the end of each
// walk earlier and holds every decision back stop_advance_samples more, and the optional step
// veto, which holds back only the short standing runs with a step inside a walk, and the optional
// step gate, which takes walking with no step near it for standing.

#include <cstddef>

#include "core/classify/classifier.hpp"
#include "core/classify/run_bridge.hpp"

namespace insoled::core {

struct post_filter_params {
  // Walking is entered at p >= 0.5 + hysteresis and left at p < 0.5 - hysteresis; in between the
  // previous state holds. 0 = the plain p >= 0.5 rule. In [0, 0.5).
  double hysteresis = 0;
  // A new state is taken only after it has been proposed for this many consecutive samples.
  // 1 = take every change at once.
  std::size_t min_duration_samples = 1;
  // After the two above: a run of standing or walking shorter than this between two runs of the
  // other state takes their state (core/classify/run_bridge.hpp). 0 or 1 = no bridge. Applied by
  // sample_pipeline and classify_recording, not by post_filter::apply.
  std::size_t bridge_samples = 0;
  // ... only where that other state then holds for at least this many samples (run_bridge.hpp).
  std::size_t bridge_confirm_samples = 0;
  // After the bridge: a walk's end is moved this many samples earlier (run_bridge.hpp), for a
  // method whose factor lags the end of the motion (COP_W's window and COP low-pass). 0 = off.
  std::size_t stop_advance_samples = 0;
  // Last: a standing run of at most this many samples between two walking runs, with a step of
  // the off-feet rule's detector in it, is walking from that step on (run_bridge.hpp,
  // step_veto.hpp); it needs that detector (off_feet_params::stepping_hold_n > 0). 0 = off.
  std::size_t step_veto_samples = 0;
  // After it: a walking decision with no step of that detector within step_gate_back_samples
  // before it or step_gate_ahead_samples after it is standing (step_gate.hpp). Both 0 = off.
  std::size_t step_gate_back_samples = 0;
  std::size_t step_gate_ahead_samples = 0;

  bool enabled() const {
    return hysteresis > 0 || min_duration_samples > 1 || bridge_samples > 1 || stop_advance_samples > 0 ||
           step_veto_samples > 0 || step_gate_back_samples > 0 || step_gate_ahead_samples > 0;
  }
};

// The bridge part of `p`, for the pipeline and classify_recording.
inline run_bridge bridge_of(const post_filter_params& p) {
  return run_bridge(p.bridge_samples, p.bridge_confirm_samples, p.stop_advance_samples, p.step_veto_samples,
                    p.step_gate_back_samples, p.step_gate_ahead_samples);
}

// Not thread-safe; one instance per stream.
class post_filter {
 public:
  explicit post_filter(const post_filter_params& p = {}) : params_(p) {}

  // Filters the standing/walking decision `raw` (off feet is passed through and resets nothing).
  classification apply(const classification& raw);
  void reset();
  const post_filter_params& params() const { return params_; }

 private:
  post_filter_params params_;
  bool have_state_ = false;
  state current_ = state::standing;
  state candidate_ = state::standing;
  std::size_t candidate_run_ = 0;
};

}  // namespace insoled::core
