#include "core/classify/force_augmentation.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/base/seeded_rng.hpp"

namespace insoled::core {

recording augment_forces(const recording& rec, const force_augmentation& aug, std::uint64_t seed) {
  seeded_rng gen(seed);
  // The insole's constants first, in a fixed order, so each part draws the same whatever the
  // others are set to.
  std::array<double, sensor_count> gain, offset_n;
  for (auto& g : gain) g = std::exp(std::log1p(aug.sensor_gain_spread) * gen.uniform(-1.0, 1.0));
  for (auto& o : offset_n) o = aug.offset_max_n * gen.uniform();
  // Per foot: one draw decides its fault (dead below dead_sensor_chance, stuck in the next
  // stuck_sensor_chance), one its sensor; the stuck level's draw only where stuck is on, so that
  // settings without it draw as they did before it existed.
  std::array<std::optional<double>, sensor_count> held_n{};  // dead: 0; stuck: the level
  for (std::size_t foot = 0; foot < 2; ++foot) {
    const double u = gen.uniform();
    const std::size_t k = foot * sensors_per_foot + static_cast<std::size_t>(gen.next_u64() % sensors_per_foot);
    if (u < aug.dead_sensor_chance) {
      held_n[k] = 0.0;
    } else if (aug.stuck_sensor_chance > 0) {
      const double level = gen.uniform(0.0, 2.0);
      if (u < aug.dead_sensor_chance + aug.stuck_sensor_chance) {
        double peak_n = 0;
        for (const auto& s : rec.samples) peak_n = std::max(peak_n, s.force_n[k]);
        held_n[k] = level * peak_n * gain[k];
      }
    }
  }
  seeded_rng noise = gen.fork();

  recording out = rec;
  out.name += " (augmented)";
  for (auto& s : out.samples)
    for (std::size_t i = 0; i < sensor_count; ++i) {
      double f = s.force_n[i];
      if (aug.noise_sd_n > 0 && f > 0) f = std::max(0.0, f + noise.normal(0.0, aug.noise_sd_n));
      f = f * gain[i] + offset_n[i];
      s.force_n[i] = held_n[i] ? *held_n[i] : f;
    }
  return out;
}

}  // namespace insoled::core
