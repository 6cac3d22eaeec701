#pragma once
// A day at home: long off-feet spells (sitting, lying, insoles off), standing up into a few
// standing spells and walking bouts (many short, few long: bout length log-normal in steps, as in
// free-living studies), sitting down again; after 16 h awake the insoles come off for the night.

#include <memory>

#include "core/sim/sim_activity.hpp"
#include "core/sim/sim_wearer.hpp"

namespace insoled::core {

struct day_params {
  double awake_h = 16;             // then 8 h not worn, then the next day
  double off_feet_median_s = 360;  // sitting/lying spell, log-normal
  double stand_median_s = 8;       // standing spell between bouts, log-normal
  double bout_steps_median = 12;   // walking bout length, log-normal (log-sd 1.1)
  double bouts_per_on_feet = 3;    // mean bouts before sitting down again
  // The day starts as the wearer stands up (insoles just put on) rather than in an off-feet
  // spell: for a live demo, where someone walks within seconds.
  bool begins_on_feet = false;
};

// Never ends: cap it with the simulator's sample limit.
std::unique_ptr<activity_source> make_day_source(const wearer& w, const day_params& p = {});

}  // namespace insoled::core
