#include "core/sample_pipeline.hpp"

#include <cassert>
#include <utility>

namespace insoled::core {

sample_pipeline::sample_pipeline(const calibration& cal, const sensor_geometry& geometry,
                                 double fs_hz, const factor_params& factors,
                                 std::unique_ptr<classifier> decide)
    : calibration_(cal), factors_(geometry, fs_hz, factors), classifier_(std::move(decide)) {
  assert(classifier_);
}

const classified_sample& sample_pipeline::push(const raw_frame& f, double t_s, bool link_gap) {
  const bool gap = !first_ && (link_gap || f.lost_before > 0);
  first_ = false;
  current_.t_s = t_s;
  current_.gap_before = gap;
  current_.force_n = calibration_.to_newtons(f.adc);
  current_.factors = factors_.push(current_.force_n, gap);
  if (gap) classifier_->reset();
  current_.result = classifier_->classify(current_.factors);
  return current_;
}

}  // namespace insoled::core
