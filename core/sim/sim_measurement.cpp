#include "core/sim/sim_measurement.hpp"

#include <algorithm>
#include <cmath>

#include "core/sim/sim_smooth.hpp"

namespace insoled::core {

measurement_params clean_insole() { return {}; }

measurement_params noisy_insole() {
  measurement_params p;
  p.noise_sd_n = 0.45;
  p.noise_rel = 0.09;
  p.noise_knee_n = 2.0;
  p.quantum_n = 0.65;
  p.dead_band_n = 0.5;
  p.hold_per_s = 0.5;
  p.hold_mean_s = 0.05;
  return p;
}

measurement::measurement(const wearer& w, measurement_params p, seeded_rng rng, double fs_hz)
    : gain_(w.sensor_gain), p_(std::move(p)), rng_(rng), dt_s_(1.0 / fs_hz) {}

double measurement::initiation_gain(std::optional<double> walk_s) const {
  if (p_.initiation_dip_share <= 0 || !walk_s || *walk_s < 0) return 1;
  // Averaged over a second a walk carries about 0.78 of the quiet-standing load (one foot at a
  // time, the mid-stance valley; docs/simulator.md), so reading g of it gives 0.78 g.
  constexpr double walking_share = 0.78;
  const double g_min = std::min(1.0, p_.initiation_dip_share / walking_share);
  const double t = *walk_s;
  const double depth = t < 0.4 ? smoothstep(t / 0.4) : t < 2.0 ? 1.0 : 1 - smoothstep((t - 2.0) / 1.5);
  return 1 - (1 - g_min) * depth;
}

void measurement::measure(const force_array& true_n, adc_array& adc, force_array& read_n,
                          std::optional<double> walk_s) {
  const double reads = initiation_gain(walk_s);
  for (std::size_t f = 0; f < 2; ++f) {
    if (hold_left_[f] > 0) {
      --hold_left_[f];
    } else if (p_.hold_per_s > 0 && rng_.chance(p_.hold_per_s * dt_s_)) {
      hold_left_[f] = std::max(1, static_cast<int>(std::lround(rng_.exponential(p_.hold_mean_s) / dt_s_)));
    }
  }
  for (std::size_t i = 0; i < sensor_count; ++i) {
    const std::size_t foot = i / sensors_per_foot;
    if (hold_left_[foot] > 0) {
      adc[i] = last_adc_[i];
    } else {
      double f = true_n[i] * gain_[i] * reads;
      const double white = p_.noise_knee_n > 0 ? p_.noise_sd_n * std::min(1.0, f / p_.noise_knee_n) : p_.noise_sd_n;
      f += rng_.normal() * (white + p_.noise_rel * f);
      f = std::max(0.0, f);
      if (p_.quantum_n > 0) f = p_.quantum_n * std::floor(f / p_.quantum_n + 0.5);
      if (f < p_.dead_band_n) f = 0;
      f = p_.saturation_n * std::tanh(f / p_.saturation_n);
      adc[i] = p_.cal.to_adc(i, f);
    }
    read_n[i] = p_.cal.to_newtons(i, adc[i]);
  }
  last_adc_ = adc;
}

}  // namespace insoled::core
