#pragma once
// The per-sample path of the daemon: raw counts -> newtons (PROTOCOL.md section 4) -> factors
// (METHOD.md section 1) -> the configured classifier, off feet included (METHOD.md sections 3, 5).
// The same steps as classify_recording() over a recording, one sample at a time: after any gap
// (lost samples or a link gap) the factors restart and the classifier is reset.
//
// Pure: time comes with the sample. Not thread-safe; one instance per stream.

#include <memory>

#include "core/calibration.hpp"
#include "core/classifier.hpp"
#include "core/factors.hpp"
#include "core/raw_frame.hpp"

namespace insoled::core {

struct classified_sample {
  double t_s = 0;              // host time of the sample (clock_mapper), s
  force_array force_n{};       // calibrated forces, sensor order
  factor_values factors;       // of this sample
  classification result;       // state (off feet included) and walking probability
  bool gap_before = false;     // samples were lost or the link was down just before this one
};

class sample_pipeline {
 public:
  // REQUIRES: `decide` is not null; fs_hz > 0 (factor_stream's requirements).
  sample_pipeline(const calibration& cal, const sensor_geometry& geometry, double fs_hz,
                  const factor_params& factors, std::unique_ptr<classifier> decide);

  // Processes the next sample. `link_gap` says the link was down before it (a reconnect); a seq
  // gap (f.lost_before > 0) counts as a gap too. The reference is valid until the next call.
  const classified_sample& push(const raw_frame& f, double t_s, bool link_gap = false);

  std::string_view method() const { return classifier_->name(); }

 private:
  calibration calibration_;
  factor_stream factors_;
  std::unique_ptr<classifier> classifier_;
  bool first_ = true;
  classified_sample current_;
};

}  // namespace insoled::core
