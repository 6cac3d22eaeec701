#pragma once
// The per-sample path of the daemon: raw counts -> newtons (PROTOCOL.md section 4) -> factors
// (METHOD.md section 1) -> the configured classifier, off feet included (METHOD.md sections 3, 5)
// -> the episode builder's input. The same steps as classify_recording() over a recording, one
// sample at a time: after any gap (lost samples or a link gap) the factors restart and the
// classifier is reset. Every sample's calibrated forces go through the sensor-fault guard first
// (core/signal/sensor_fault_guard.hpp: the detector, and the reading of a sensor with a fault
// declared replaced by an estimate, for the factors only; force_n keeps what the insole read),
// whose state each output sample carries (and its classified_sample as the mask faulty_sensors).
//
// Pure: time comes with the sample. Not thread-safe; one instance per stream.

#include <cstddef>
#include <deque>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "core/classify/classified_sample.hpp"
#include "core/classify/classifier.hpp"
#include "core/classify/run_bridge.hpp"
#include "core/classify/tam.hpp"
#include "core/insole/calibration.hpp"
#include "core/signal/factors.hpp"
#include "core/signal/sensor_fault_guard.hpp"
#include "core/signal/sensor_faults.hpp"
#include "core/wire/raw_frame.hpp"

namespace insoled::core {

struct pipeline_sample {
  classified_sample sample;          // what the episode builder takes: t_s, state, confidence, ...
  double walking_probability = 0;    // the classifier's, in [0, 1]
  force_array force_n{};             // calibrated forces, sensor order
  factor_values factors;             // of this sample
  sensor_fault_state sensor_faults;  // the sensor-fault detector's state after this sample
};

// What the pipeline has learnt about the wearer and their insole, as opposed to the stream: kept
// in the daemon's database across a restart (db/learnt_state_store.hpp).
struct wearer_learnt {
  off_feet_learnt off_feet;                 // the standing load (core/classify/off_feet.hpp)
  std::optional<force_array> swing_zero_n;  // the sensors' zeros (core/signal/swing_zero.hpp)
  sensor_fault_state sensor_faults;         // the faults found (core/signal/sensor_faults.hpp)

  bool operator==(const wearer_learnt&) const = default;
};

class sample_pipeline {
 public:
  // `steps`: the GRF_TH per foot (eq. 14) that step detection uses downstream (the model's TAM
  // thresholds; zeros switch step detection off). `bridge`: the post-filter's bridge over short
  // runs (core/classify/run_bridge.hpp, bridge_of(post-filter); default none), which holds every sample
  // back bridge.lag_samples(). REQUIRES: `decide` is not null; fs_hz > 0.
  sample_pipeline(const calibration& cal, const sensor_geometry& geometry, double fs_hz, const factor_params& factors,
                  std::unique_ptr<classifier> decide, const tam_params& steps = {}, run_bridge bridge = run_bridge());

  // Processes the next sample. `t_s`: its host time (clock_mapper), s since the Unix epoch.
  // `link_gap` says the link was down before it (a reconnect); a seq gap (f.lost_before > 0)
  // counts as a gap too. Returns the samples whose decision is now final, oldest first: without
  // a bridge this one; with one, the sample lag_samples() before it (none while the first
  // ones come in), and after a gap first all those held back from before it. The span is valid
  // until the next call.
  std::span<const pipeline_sample> push(const raw_frame& f, double t_s, bool link_gap = false);

  // The same for a sample already in newtons (a recording: `insoled summarize`); `gap` says
  // samples were lost just before it.
  std::span<const pipeline_sample> push_forces(const force_array& force_n, double t_s, bool gap);

  // The stream has ended or the link went down: releases every sample held back (their open run
  // kept). The next sample starts afresh, as after a gap.
  std::span<const pipeline_sample> finish();

  std::string_view method() const { return classifier_->name(); }

  wearer_learnt learnt() const;
  // Puts back what an earlier run learnt (before the first sample; what the model does not use is
  // ignored).
  void restore(const wearer_learnt& l);
  std::size_t lag_samples() const { return bridge_.lag_samples(); }
  // The longest a decision waits: lag_samples(), or more for the few that the step veto holds
  // (run_bridge::max_hold_samples()).
  std::size_t max_lag_samples() const { return bridge_.lag_samples() + bridge_.max_hold_samples(); }
  // The sensor faults as of the last sample pushed (since_t_s in the samples' t_s).
  const sensor_fault_state& sensor_faults() const { return fault_state_; }

 private:
  void release();

  calibration calibration_;
  factor_stream factors_;
  std::unique_ptr<classifier> classifier_;
  tam_params steps_;
  run_bridge bridge_;
  sensor_fault_guard fault_guard_;
  sensor_fault_state fault_state_;
  bool first_ = true;
  bool restart_ = false;                 // finish() was called: the next sample follows a gap
  std::deque<pipeline_sample> pending_;  // decided, held back by the bridge
  std::vector<pipeline_sample> released_;
};

}  // namespace insoled::core
