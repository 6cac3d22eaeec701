#include "core/classify/force_augmentation.hpp"

#include <algorithm>
#include <cmath>

#include "core/base/seeded_rng.hpp"

namespace insoled::core {

recording augment_forces(const recording& rec, const force_augmentation& aug, std::uint64_t seed) {
  seeded_rng gen(seed);
  // The insole's constants first, in a fixed order, so each part draws the same whatever the
  // others are set to.
  std::array<double, sensor_count> gain, offset_n;
  for (auto& g : gain) g = std::exp(std::log1p(aug.sensor_gain_spread) * gen.uniform(-1.0, 1.0));
  for (auto& o : offset_n) o = aug.offset_max_n * gen.uniform();
  std::array<bool, sensor_count> dead{};
  for (std::size_t foot = 0; foot < 2; ++foot) {
    const bool fails = gen.chance(aug.dead_sensor_chance);
    const std::size_t k = static_cast<std::size_t>(gen.next_u64() % sensors_per_foot);
    if (fails) dead[foot * sensors_per_foot + k] = true;
  }
  seeded_rng noise = gen.fork();

  recording out = rec;
  out.name += " (augmented)";
  for (auto& s : out.samples)
    for (std::size_t i = 0; i < sensor_count; ++i) {
      double f = s.force_n[i];
      if (aug.noise_sd_n > 0 && f > 0) f = std::max(0.0, f + noise.normal(0.0, aug.noise_sd_n));
      f = f * gain[i] + offset_n[i];
      s.force_n[i] = dead[i] ? 0.0 : f;
    }
  return out;
}

}  // namespace insoled::core
