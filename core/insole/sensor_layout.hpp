#pragma once
// The ten force sensors of a pair of insoles and where they sit (PROTOCOL.md section 1).

#include <array>
#include <cstddef>
#include <string_view>

namespace insoled::core {

inline constexpr std::size_t sensor_count = 10;
inline constexpr std::size_t sensors_per_foot = 5;

// The wearer heights the sensor geometry is made for, metres: the configuration's
// wearer.height_m, a recording's `# height_m:` and `insoled decode --height` all take this range.
inline constexpr double min_height_m = 0.5;
inline constexpr double max_height_m = 2.5;

// Indices into every sensor array; the order is fixed by the wire format.
enum sensor_index : std::size_t {
  l_toe = 0,
  l_met1,
  l_met5,
  l_mid,
  l_heel,
  r_toe,
  r_met1,
  r_met5,
  r_mid,
  r_heel,
};

inline constexpr std::array<std::string_view, sensor_count> sensor_names = {
    "l_toe", "l_met1", "l_met5", "l_mid", "l_heel", "r_toe", "r_met1", "r_met5", "r_mid", "r_heel"};

// One value per sensor, in sensor order (newtons when it holds forces).
using force_array = std::array<double, sensor_count>;

// Sensor positions in metres for a wearer of a given height. x points to the wearer's right,
// y forward; the origin is midway between the heels at the back edge of the foot.
struct sensor_geometry {
  std::array<double, sensor_count> x_m{};
  std::array<double, sensor_count> y_m{};
  double hip_width_m = 0;    // L = 0.191 H, the distance used by COP_gradient (eq. 7)
  double foot_length_m = 0;  // l = 0.152 H
  double foot_width_m = 0;   // w = 0.055 H
};

// REQUIRES: height_m > 0.
sensor_geometry make_sensor_geometry(double height_m);

}  // namespace insoled::core
