#include "core/sim/sim_off_feet.hpp"

#include <algorithm>
#include <cmath>

namespace insoled::core {

namespace {

// Sitting with the feet on the floor: mostly heel, some forefoot.
constexpr site_array sitting_sites{0.12, 0.13, 0.12, 0.13, 0.50};

}  // namespace

off_feet_model::off_feet_model(const wearer& w, seeded_rng rng) : w_(&w), rng_(rng) { start(activity_kind::sit); }

void off_feet_model::start(activity_kind kind) {
  kind_ = kind;
  offset_n_.fill(0);
  drift_ = {0, 0};
  if (kind == activity_kind::sit) {
    const double each = w_->standing_load_n * rng_.uniform(0.03, 0.10);
    foot_n_ = {each * rng_.lognormal(1.0, 0.3), each * rng_.lognormal(1.0, 0.3)};
    // Legs crossed: one foot off the floor for the whole spell.
    if (rng_.chance(0.2)) foot_n_[rng_.chance(0.5) ? 0 : 1] = 0;
  } else {
    foot_n_ = {0, 0};
    for (int k = 0; k < 2; ++k)
      if (rng_.chance(0.3)) offset_n_[static_cast<std::size_t>(rng_.uniform(0, 10))] = rng_.uniform(0.05, 0.6);
  }
}

force_array off_feet_model::step(double dt_s) {
  force_array out = offset_n_;
  if (kind_ != activity_kind::sit) return out;
  const double a = std::exp(-dt_s / 15.0);
  for (std::size_t f = 0; f < 2; ++f) {
    drift_[f] = a * drift_[f] + 0.35 * std::sqrt(1 - a * a) * rng_.normal();
    const double load = foot_n_[f] * std::max(0.0, 1 + drift_[f]);
    for (std::size_t k = 0; k < sensors_per_foot; ++k) out[5 * f + k] = sitting_sites[k] * load;
  }
  return out;
}

force_array off_feet_model::sitting_loads() const {
  force_array out{};
  const auto each = kind_ == activity_kind::sit
                        ? foot_n_
                        : std::array<double, 2>{0.06 * w_->standing_load_n, 0.06 * w_->standing_load_n};
  for (std::size_t f = 0; f < 2; ++f)
    for (std::size_t k = 0; k < sensors_per_foot; ++k) out[5 * f + k] = sitting_sites[k] * each[f];
  return out;
}

}  // namespace insoled::core
