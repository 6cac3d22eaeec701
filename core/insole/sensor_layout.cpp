#include "core/insole/sensor_layout.hpp"

#include <cassert>

namespace insoled::core {

sensor_geometry make_sensor_geometry(double height_m) {
  assert(height_m > 0);
  sensor_geometry g;
  g.hip_width_m = 0.191 * height_m;
  g.foot_length_m = 0.152 * height_m;
  g.foot_width_m = 0.055 * height_m;
  const double half_l = g.hip_width_m * 0.5;
  const double quarter_w = 0.25 * g.foot_width_m;
  const double l = g.foot_length_m;
  // Left foot: toe and 1st metatarsal lie medial (towards +x), 5th metatarsal and cuboid lateral.
  g.x_m = {-half_l + quarter_w, -half_l + quarter_w, -half_l - quarter_w, -half_l - quarter_w, -half_l,
           half_l - quarter_w,  half_l - quarter_w,  half_l + quarter_w,  half_l + quarter_w,  half_l};
  g.y_m = {l * 0.85, l * 0.73, l * 0.64, l * 0.50, l * 0.15, l * 0.85, l * 0.73, l * 0.64, l * 0.50, l * 0.15};
  return g;
}

}  // namespace insoled::core
