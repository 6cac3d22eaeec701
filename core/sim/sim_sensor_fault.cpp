#include "core/sim/sim_sensor_fault.hpp"

#include <algorithm>

namespace insoled::core {

std::optional<injected_fault> parse_injected_fault(std::string_view name) {
  if (name == "none") return injected_fault::none;
  if (name == "dead") return injected_fault::dead;
  if (name == "stuck") return injected_fault::stuck;
  if (name == "saturated") return injected_fault::saturated;
  if (name == "noisy") return injected_fault::noisy;
  if (name == "swapped") return injected_fault::swapped;
  return std::nullopt;
}

sensor_fault_injector::sensor_fault_injector(const sensor_fault_injection& f, std::uint64_t seed) : f_(f), rng_(seed) {}

void sensor_fault_injector::apply(double t_s, force_array& force_n) {
  if (f_.kind == injected_fault::none || t_s < f_.start_s || f_.sensor >= sensor_count) return;
  double& x = force_n[f_.sensor];
  switch (f_.kind) {
    case injected_fault::none: break;
    case injected_fault::dead: x = 0; break;
    case injected_fault::stuck:
      if (!held_n_) held_n_ = f_.stuck_n > 0 ? f_.stuck_n : x;
      x = *held_n_;
      break;
    case injected_fault::saturated: x = f_.full_scale_n; break;
    case injected_fault::noisy: x = std::max(0.0, x + f_.noise_sd_n * rng_.normal()); break;
    case injected_fault::swapped: std::swap(x, force_n[(f_.sensor + sensors_per_foot) % sensor_count]); break;
  }
}

}  // namespace insoled::core
