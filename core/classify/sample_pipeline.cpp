#include "core/classify/sample_pipeline.hpp"

#include <cassert>
#include <utility>

namespace insoled::core {

sample_pipeline::sample_pipeline(const calibration& cal, const sensor_geometry& geometry, double fs_hz,
                                 const factor_params& factors, std::unique_ptr<classifier> decide,
                                 const tam_params& steps, run_bridge bridge)
    : calibration_(cal),
      factors_(geometry, fs_hz, factors),
      classifier_(std::move(decide)),
      steps_(steps),
      bridge_(std::move(bridge)),
      fault_guard_(cal.full_scale_n(), fs_hz) {
  assert(classifier_);
}

std::span<const pipeline_sample> sample_pipeline::push(const raw_frame& f, double t_s, bool link_gap) {
  return push_forces(calibration_.to_newtons(f.adc), t_s, link_gap || f.lost_before > 0);
}

std::span<const pipeline_sample> sample_pipeline::push_forces(const force_array& force_n, double t_s, bool any_gap) {
  const bool gap = !first_ && (any_gap || restart_);
  first_ = false;
  restart_ = false;
  released_.clear();
  if (gap) {
    bridge_.finish();
    release();
    classifier_->reset();
    fault_guard_.reset();
  }
  force_array guarded_n = force_n;
  if (fault_guard_.apply(guarded_n)) {
    const auto& now = fault_guard_.faults();
    for (std::size_t k = 0; k < sensor_count; ++k)
      if (now[k] != fault_state_.fault[k]) {
        fault_state_.fault[k] = now[k];
        fault_state_.since_t_s[k] = now[k] == sensor_fault::none ? 0.0 : t_s;
      }
  }
  pipeline_sample current;
  current.sensor_faults = fault_state_;
  current.force_n = force_n;
  current.factors = factors_.push(guarded_n, gap);
  const classification c = classifier_->classify(current.factors);
  current.walking_probability = c.walking_probability;

  auto& s = current.sample;
  s.t_s = t_s;
  s.st = c.state;
  s.gap_before = gap;
  s.grf_l_n = current.factors.grf_l_n;
  s.grf_r_n = current.factors.grf_r_n;
  s.grf_th_l_n = steps_.left_th_n;
  s.grf_th_r_n = steps_.right_th_n;
  s.faulty_sensors = faulty_mask(fault_state_.fault);
  pending_.push_back(current);
  bridge_.push(c.state, c.step);
  release();
  return released_;
}

std::span<const pipeline_sample> sample_pipeline::finish() {
  released_.clear();
  bridge_.finish();
  release();
  restart_ = !first_;
  return released_;
}

wearer_learnt sample_pipeline::learnt() const {
  return {classifier_->learnt(), factors_.swing_zeros_n(), fault_state_};
}

void sample_pipeline::restore(const wearer_learnt& l) {
  fault_guard_.restore(l.sensor_faults.fault);
  fault_state_ = l.sensor_faults;
  classifier_->restore(l.off_feet);
  if (l.swing_zero_n) factors_.restore_swing_zeros(*l.swing_zero_n);
}

void sample_pipeline::release() {
  while (bridge_.ready()) {
    pipeline_sample p = std::move(pending_.front());
    pending_.pop_front();
    auto& s = p.sample;
    s.st = bridge_.pop();
    // The probability of the state decided (below 0.5 where the bridge overruled the
    // classifier); off feet is a rule, certain when it fires.
    s.confidence = s.st == state::walking    ? p.walking_probability
                   : s.st == state::standing ? 1 - p.walking_probability
                                             : 1.0;
    released_.push_back(std::move(p));
  }
}

}  // namespace insoled::core
