#pragma once
// From raw 12-bit ADC counts to newtons (PROTOCOL.md section 4).

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/insole/sensor_layout.hpp"

namespace insoled::core {

inline constexpr std::uint16_t adc_max = 4095;  // largest valid count
inline constexpr double default_f0_n = 25.0;    // divider constant F0 of the default model

using adc_array = std::array<std::uint16_t, sensor_count>;

// One (adc, newtons) point of a per-sensor calibration table.
struct calibration_point {
  double adc = 0;
  double force_n = 0;
};

// How one sensor maps counts to force: the divider model F = F0 adc / (4095 - adc), or, when
// `table` is not empty, linear interpolation between its points (sorted by adc, clamped at the
// ends). Counts >= 4095 are saturated and read as 4094.
struct sensor_calibration {
  double f0_n = default_f0_n;
  std::vector<calibration_point> table;
};

class calibration {
 public:
  // Every sensor on the default divider model.
  calibration() = default;
  // REQUIRES: each table, when given, has at least two points with strictly increasing adc.
  explicit calibration(std::array<sensor_calibration, sensor_count> sensors);

  double to_newtons(std::size_t sensor, std::uint16_t adc) const;
  force_array to_newtons(const adc_array& adc) const;
  // Per sensor, the force its ADC's full scale (count 4094; 4095 reads as 4094) reads as: what a
  // saturated sensor reports.
  force_array full_scale_n() const;

  // The inverse, for simulators: the nearest count whose force is closest to force_n (rounded,
  // clamped to 0..4094). Saturation is therefore real: forces above F(4094) read back as F(4094).
  std::uint16_t to_adc(std::size_t sensor, double force_n) const;

  const sensor_calibration& sensor(std::size_t i) const { return sensors_[i]; }

 private:
  std::array<sensor_calibration, sensor_count> sensors_{};
};

}  // namespace insoled::core
