#pragma once
// Force-level augmentation of training recordings: a seeded copy of a recording as another
// insole of the same kind would have measured it. FSRs differ from sensor to sensor in gain,
// carry a preload where the shoe presses on them, fail (a dead sensor reads 0, a stuck one holds
// one value) and are noisy;
// an ANN that has only seen one simulated insole keys on details of it that a real one breaks
// (a +1 N preload per sensor defines the swing foot's COP and turned real walking into standing).
// The factors of the copy are computed from its forces as from any recording, so every factor
// sees the perturbation consistently.

#include <cstdint>

#include "core/recording/recording.hpp"

namespace insoled::core {

struct force_augmentation {
  // Each sensor's force times a gain drawn log-uniformly from [1 / (1 + s), 1 + s]. 0 = off.
  double sensor_gain_spread = 0;
  // Each sensor's force plus a constant offset drawn uniformly from [0, offset_max_n] N (a
  // preload, present in swing too). 0 = off.
  double offset_max_n = 0;
  // Per foot, the chance that one of its five sensors (drawn uniformly) reads 0 throughout.
  double dead_sensor_chance = 0;
  // Per foot, the chance that one of its sensors holds one value throughout instead: a level drawn
  // uniformly from [0, 2] x that sensor's largest reading in the recording (a stuck cell reads
  // anything up to twice its usual peak). A foot gets at most one fault: dead with
  // dead_sensor_chance, else stuck with this; the two together at most 1.
  double stuck_sensor_chance = 0;
  // Gaussian noise of this SD in N on every reading above 0, the result clipped at 0. 0 = off.
  double noise_sd_n = 0;

  bool enabled() const {
    return sensor_gain_spread > 0 || offset_max_n > 0 || dead_sensor_chance > 0 || stuck_sensor_chance > 0 ||
           noise_sd_n > 0;
  }
  bool operator==(const force_augmentation&) const = default;
};

// A copy of `rec` with every force perturbed as `aug` says; the same (rec, aug, seed) give the
// same copy bit for bit on every platform (core/seeded_rng.hpp). Times, labels and header are kept;
// the name gets the suffix " (augmented)". Forces stay >= 0.
recording augment_forces(const recording& rec, const force_augmentation& aug, std::uint64_t seed);

}  // namespace insoled::core
