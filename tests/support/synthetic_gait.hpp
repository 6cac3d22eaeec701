#pragma once
// Constructed labelled recordings for tests: quiet standing (both feet loaded, slow sway), then
// walking (each foot 60 % stance with a heel-to-toe roll, 40 % swing, the feet half a stride
// apart), then standing again. `shuffle_n` leaves that much force on the swing foot's toe, as a
// shuffling patient would. Deterministic.
//
// Kept beside core/sim on purpose: the tests of the classifiers and the signal link only their own
// libraries (the classifiers must not know the simulator), and they need a walk whose every sample
// is known in closed form, not a realistic one. Tests that need realism use the simulator
// (tests/core/sim/simulator_fixture.hpp).

#include <cmath>
#include <numbers>
#include <string>

#include "core/recording/recording.hpp"

namespace insoled::test {

struct gait_shape {
  double stand_s = 3.0;
  double walk_s = 6.0;
  double stride_s = 1.1;
  double shuffle_n = 0.0;
  double height_m = 1.70;
  unsigned noise_seed = 1;
  std::string group = "healthy";
};

inline core::recording synthetic_gait(const gait_shape& g, const std::string& name = "synthetic") {
  core::recording r;
  r.name = name;
  r.header.subject = name;
  r.header.group = g.group;
  r.header.height_m = g.height_m;
  r.header.fs_hz = 100;
  unsigned s = g.noise_seed * 2654435761u + 1;
  const auto noise = [&s] {  // small deterministic noise in [-0.5, 0.5) N
    s = s * 1103515245u + 12345u;
    return static_cast<double>((s >> 8) & 0xffff) / 65536.0 - 0.5;
  };
  const double total_s = 2 * g.stand_s + g.walk_s;
  const auto n = static_cast<std::size_t>(total_s * 100);
  for (std::size_t i = 0; i < n; ++i) {
    core::recorded_sample x;
    x.t_s = static_cast<double>(i) / 100.0;
    const double t = x.t_s;
    const bool walking = t >= g.stand_s && t < g.stand_s + g.walk_s;
    x.reference = walking ? core::state::walking : core::state::standing;
    for (int foot = 0; foot < 2; ++foot) {
      double f[5];
      if (!walking) {
        const double sway = 0.1 * std::sin(2 * std::numbers::pi * 0.3 * t + foot);
        f[0] = 5 * (1 + sway);
        f[1] = 8 * (1 + sway);
        f[2] = 5;
        f[3] = 4;
        f[4] = 13 * (1 - sway);
      } else {
        double phase = std::fmod((t - g.stand_s) / g.stride_s + 0.5 * foot, 1.0);
        if (phase < 0.6) {
          const double u = phase / 0.6;  // heel to toe over stance
          const double load = 70 * std::sin(std::numbers::pi * u) + 20;
          f[4] = load * (1 - u) * 0.6;
          f[3] = load * 0.1;
          f[2] = load * 0.1;
          f[1] = load * u * 0.4;
          f[0] = load * u * 0.3;
        } else {
          f[0] = g.shuffle_n;
          f[1] = 0;
          f[2] = 0;
          f[3] = 0;
          f[4] = 0;
        }
      }
      for (int k = 0; k < 5; ++k)
        x.force_n[static_cast<std::size_t>(foot * 5 + k)] = std::max(0.0, f[k] + 0.2 * noise());
    }
    r.samples.push_back(x);
  }
  return r;
}

}  // namespace insoled::test
