#pragma once
// A faulty sensor, injected into what an insole reads (for the fault detector and its tests): dead (reads nothing),
// stuck (holds one reading), saturated (pinned at the ADC's full scale), noisy (erratic: noise
// far above its neighbours'), swapped (the sensor's channel exchanged with its mirror's on the
// other insole, e.g. l_heel <-> r_heel: both read the other foot's site). Applied to calibrated forces, so it serves
// simulated and real recordings alike. Deterministic for a seed.

#include <cstdint>
#include <optional>
#include <string_view>

#include "core/base/seeded_rng.hpp"
#include "core/insole/sensor_layout.hpp"

namespace insoled::core {

enum class injected_fault : std::uint8_t { none, dead, stuck, saturated, noisy, swapped };
std::optional<injected_fault> parse_injected_fault(std::string_view name);  // "dead", "stuck", ...

struct sensor_fault_injection {
  injected_fault kind = injected_fault::none;
  std::size_t sensor = 0;        // sensor order of PROTOCOL.md section 1
  double start_s = 0;            // from this sample time on
  double stuck_n = 0;            // stuck: the value held (0: the reading at start_s)
  double noise_sd_n = 2.0;       // noisy: sd of the added noise (N), readings kept >= 0
  double full_scale_n = 102350;  // saturated: the default calibration's reading of ADC 4094
};

// Not thread-safe.
class sensor_fault_injector {
 public:
  sensor_fault_injector(const sensor_fault_injection& f, std::uint64_t seed);
  // Changes `force_n`, the readings of the sample at `t_s`, as the fault would.
  void apply(double t_s, force_array& force_n);

 private:
  sensor_fault_injection f_;
  seeded_rng rng_;
  std::optional<double> held_n_;
};

}  // namespace insoled::core
