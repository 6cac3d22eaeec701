#include "core/sim/simulator.hpp"

#include <cassert>
#include <cmath>

namespace insoled::core {

namespace {
seeded_rng seeded(std::uint64_t seed, std::uint64_t salt) { return seeded_rng(seed ^ (salt * 0x9e3779b97f4a7c15ULL)); }
}  // namespace

simulator::simulator(wearer w, std::unique_ptr<activity_source> plan, measurement_params m, std::uint64_t seed,
                     double fs_hz, std::uint64_t limit_samples)
    : wearer_(std::make_unique<wearer>(std::move(w))),
      plan_(std::move(plan)),
      rng_(seeded(seed, 1)),
      fs_hz_(fs_hz),
      limit_samples_(limit_samples),
      body_(*wearer_, seeded(seed, 2), fs_hz),
      measurement_(*wearer_, std::move(m), seeded(seed, 3), fs_hz) {
  assert(plan_ && fs_hz > 0);
  advance_activity();
}

void simulator::advance_activity() {
  while (body_.activity_done()) {
    auto a = plan_->next(rng_, static_cast<double>(index_) / fs_hz_);
    if (!a) {
      done_ = true;
      return;
    }
    body_.start(*a);
  }
}

const sim_sample& simulator::next() {
  assert(!done_);
  if (limit_samples_ > 0 && index_ + 1 >= limit_samples_) done_ = true;
  const body_sample b = body_.step();
  sample_.index = index_;
  sample_.t_s = static_cast<double>(index_) / fs_hz_;
  ++index_;
  sample_.true_force_n = b.force_n;
  sample_.state = b.state;
  sample_.heel_strikes = b.heel_strikes;
  sample_.swing = b.swing;
  measurement_.measure(b.force_n, sample_.adc, sample_.force_n, b.walk_s);
  sample_.activity = body_.current_activity();
  if (!done_) advance_activity();
  return sample_;
}

recorded_sample to_recorded(const sim_sample& s) {
  recorded_sample r;
  r.t_s = std::round(s.t_s * 1e6) / 1e6;
  for (std::size_t i = 0; i < sensor_count; ++i) r.force_n[i] = std::round(s.force_n[i] * 100) / 100;
  r.reference = static_cast<state>(s.state);  // 0, 1 or 2 (sim_sample.state)
  return r;
}

recording_header simulator::header() const {
  recording_header h;
  h.subject = wearer_->subject;
  h.group = std::string(to_string(wearer_->group));
  h.height_m = wearer_->height_m;
  h.fs_hz = fs_hz_;
  h.extra["source"] = "insoled simulate";
  if (wearer_->has_affected_side) h.extra["affected_side"] = wearer_->affected == foot_side::left ? "left" : "right";
  if (wearer_->group == sim_group::patient && wearer_->kind == patient_type::parkinsonian)
    h.extra["patient_type"] = "parkinsonian";
  return h;
}

}  // namespace insoled::core
