#pragma once
// The footfall timeline of one walking bout, drawn when the bout starts: the anticipatory
// postural adjustment, foot-offs and heel strikes of both feet, dragged swings, and the reference
// label times by the motion-capture rule (PROTOCOL.md section 5).

#include <vector>

#include "core/sim_rng.hpp"
#include "core/sim_rollover.hpp"
#include "core/sim_wearer.hpp"

namespace insoled::core {

// One stance of one foot, in seconds from the start of the bout. The first stance of each foot
// began before the bout (heel_strike_s < 0 is virtual) and the last never ends (foot_off_s = inf).
struct stance_interval {
  double heel_strike_s = 0;
  double foot_off_s = 0;
  double stance_s = 0;          // nominal stance duration, for the roll-over phase
  double load_scale = 1;        // stride-to-stride load variation of the whole foot
  site_array site_scale{1, 1, 1, 1, 1};  // ... and of each site (how the foot lands differs)
  // The swing that follows this stance: dragged (forefoot kept loaded) and with what load (N).
  bool dragged_after = false;
  double drag_load_n = 0;
};

struct walk_plan {
  foot_side first_swing = foot_side::left;
  double apa_end_s = 0;        // APA runs from 0 to here; the first foot-off follows
  double first_foot_off_s = 0;
  double last_heel_strike_s = 0;
  double label_start_s = 0;    // trunk starts to move: walking from here ...
  double label_end_s = 0;      // ... until the trunk is at rest
  double end_s = 0;            // the bout is over, the wearer stands quietly
  double settle_s = 0.4;       // time to blend from the last stance into quiet standing
  double speed_mps = 0;
  double cycle_s = 0;
  int steps = 0;               // heel strikes in the bout
  std::array<std::vector<stance_interval>, 2> stances;  // [left, right], in time order
  std::array<rollover_profile, 2> profile;              // per foot
};

// REQUIRES: distance_m > 0, speed_scale > 0.
walk_plan make_walk_plan(const wearer& w, double distance_m, double speed_scale, sim_rng& rng);

}  // namespace insoled::core
