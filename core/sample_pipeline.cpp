#include "core/sample_pipeline.hpp"

#include <cassert>
#include <utility>

namespace insoled::core {

sample_pipeline::sample_pipeline(const calibration& cal, const sensor_geometry& geometry,
                                 double fs_hz, const factor_params& factors,
                                 std::unique_ptr<classifier> decide, const tam_params& steps)
    : calibration_(cal),
      factors_(geometry, fs_hz, factors),
      classifier_(std::move(decide)),
      steps_(steps) {
  assert(classifier_);
}

const pipeline_sample& sample_pipeline::push(const raw_frame& f, double t_s, bool link_gap) {
  return push_forces(calibration_.to_newtons(f.adc), t_s, link_gap || f.lost_before > 0);
}

const pipeline_sample& sample_pipeline::push_forces(const force_array& force_n, double t_s, bool any_gap) {
  const bool gap = !first_ && any_gap;
  first_ = false;
  current_.force_n = force_n;
  current_.factors = factors_.push(current_.force_n, gap);
  if (gap) classifier_->reset();
  const classification c = classifier_->classify(current_.factors);
  current_.walking_probability = c.walking_probability;

  auto& s = current_.sample;
  s.t_s = t_s;
  s.st = c.state;
  // The probability of the state decided; off feet is a rule, certain when it fires.
  s.confidence = c.state == state::walking    ? c.walking_probability
                 : c.state == state::standing ? 1 - c.walking_probability
                                              : 1.0;
  s.gap_before = gap;
  s.grf_l_n = current_.factors.grf_l_n;
  s.grf_r_n = current_.factors.grf_r_n;
  s.grf_th_l_n = steps_.left_th_n;
  s.grf_th_r_n = steps_.right_th_n;
  return current_;
}

}  // namespace insoled::core
