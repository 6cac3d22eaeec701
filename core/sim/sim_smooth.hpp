#pragma once
// Small shaping functions shared by the simulator's models.

namespace insoled::core {

// 0 below 0, 1 above 1, a C1-smooth ramp between.
inline double smoothstep(double u) {
  if (u <= 0) return 0;
  if (u >= 1) return 1;
  return u * u * (3 - 2 * u);
}

}  // namespace insoled::core
