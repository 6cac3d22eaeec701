#include "core/sim/sim_standing.hpp"

#include <algorithm>
#include <cmath>

namespace insoled::core {

double standing_model::ou::step(double dt_s, double scale, seeded_rng& rng) {
  // Ornstein-Uhlenbeck, exact discretisation; stationary sd = sd * scale.
  const double a = std::exp(-dt_s / tau_s);
  x = a * x + sd * scale * std::sqrt(1 - a * a) * rng.normal();
  return x;
}

standing_model::standing_model(const wearer& w, seeded_rng rng) : w_(&w), rng_(rng) {
  ap_fast_ = {0, 0.5, 0.6 * w.sway_ap_sd_m};
  ap_slow_ = {0, 3.0, 0.8 * w.sway_ap_sd_m};
  ap_diff_ = {0, 0.4, 0.25 * w.sway_ap_sd_m};
  share_ = {0, 1.2, w.sway_share_sd};
  // Start the slow processes in their stationary state.
  ap_slow_.x = ap_slow_.sd * rng_.normal();
  share_.x = share_.sd * rng_.normal();
}

void standing_model::excite(double extra, double tau_s) {
  extra_ = std::max(extra_, extra);
  extra_tau_s_ = tau_s;
}

standing_pose standing_model::step(double dt_s) {
  const double scale = 1 + extra_;
  extra_ *= std::exp(-dt_s / extra_tau_s_);
  // Spontaneous weight shifts: a new target share now and then, approached in about 0.6 s.
  if (rng_.chance(w_->weight_shifts_per_s * dt_s)) {
    shift_target_ = rng_.chance(0.15) ? (rng_.chance(0.5) ? 1 : -1) * rng_.uniform(0.12, 0.22) : rng_.normal(0, 0.05);
  }
  shift_ += (shift_target_ - shift_) * (1 - std::exp(-dt_s / 0.6));
  // Fidgets: a quick differential roll of one foot, held, then released.
  if (fidget_hold_s_ > 0) {
    fidget_hold_s_ -= dt_s;
    if (fidget_hold_s_ <= 0) fidget_target_ = 0;
  } else if (rng_.chance(w_->fidgets_per_s * dt_s)) {
    fidget_target_ = (rng_.chance(0.5) ? 1 : -1) * rng_.uniform(0.01, 0.025);
    fidget_hold_s_ = rng_.uniform(0.3, 1.5);
  }
  fidget_ += (fidget_target_ - fidget_) * (1 - std::exp(-dt_s / (fidget_target_ != 0 ? 0.05 : 0.12)));
  const double common = ap_fast_.step(dt_s, scale, rng_) + ap_slow_.step(dt_s, 1, rng_);
  const double diff = ap_diff_.step(dt_s, scale, rng_) + fidget_;
  standing_pose p;
  p.right_share = std::clamp(w_->right_share + shift_ + share_.step(dt_s, scale, rng_), 0.1, 0.9);
  p.tilt_l_m = common - 0.5 * (diff + w_->stance_offset_m);
  p.tilt_r_m = common + 0.5 * (diff + w_->stance_offset_m);
  return p;
}

site_array standing_site_loads(const wearer& w, const site_array& y, double foot_load_n, double tilt_m) {
  double mean = 0, var = 0;
  for (std::size_t k = 0; k < sensors_per_foot; ++k) mean += w.standing_sites[k] * y[k];
  for (std::size_t k = 0; k < sensors_per_foot; ++k) var += w.standing_sites[k] * (y[k] - mean) * (y[k] - mean);
  // Exponential tilt: to first order the COP moves by beta * var = tilt_m.
  const double beta = tilt_m / var;
  site_array out;
  double sum = 0;
  for (std::size_t k = 0; k < sensors_per_foot; ++k) {
    out[k] = w.standing_sites[k] * std::exp(std::clamp(beta * (y[k] - mean), -4.0, 4.0));
    sum += out[k];
  }
  for (auto& v : out) v *= foot_load_n / sum;
  return out;
}

}  // namespace insoled::core
