#pragma once
// What a simulated wearer does, one activity after another. A scenario (a trial, a day at home)
// is an activity_source that hands out activities on demand, so a day is never held in memory.

#include <optional>

#include "core/base/seeded_rng.hpp"

namespace insoled::core {

enum class activity_kind : std::uint8_t {
  stand,     // quiet standing with sway and weight shifts (state 0)
  walk,      // gait initiation with APAs, steady walking, termination (states 0 -> 1 -> 0)
  sit,       // off feet, feet resting on the floor: small residual load (state 2)
  lie,       // off feet, insoles unloaded (state 2)
  not_worn,  // insoles off the feet (state 2)
  stand_up,  // sit to stand (2 -> 0)
  sit_down,  // stand to sit (0 -> 2)
};

struct activity {
  activity_kind kind = activity_kind::stand;
  double duration_s = 0;    // everything but walk (walk lasts as long as its steps take)
  double distance_m = 0;    // walk only; at least two steps are taken
  double speed_scale = 1;   // walk only: speed relative to the wearer's habitual speed
  double turn_every_m = 0;  // walk only: a turn after every so many metres (0 = straight)
};

// Not thread-safe. Returns std::nullopt when the scenario is over.
class activity_source {
 public:
  virtual ~activity_source() = default;
  // The activity that starts at t_s seconds from the start of the simulation.
  virtual std::optional<activity> next(seeded_rng& rng, double t_s) = 0;
};

}  // namespace insoled::core
