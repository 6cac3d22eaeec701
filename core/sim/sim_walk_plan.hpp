#pragma once
// The footfall timeline of one walking bout, drawn when the bout starts: the anticipatory
// postural adjustment, foot-offs and heel strikes of both feet, dragged swings, turns and
// hesitations, and the reference label times by the motion-capture rule (PROTOCOL.md section 5).
//
// Times in the stance lists and label times are "plan time": the bout as it would run without
// its slowed double supports and hesitations. Each time_warp lets the plan run slower (or
// nearly stop) for a stretch of real time; plan_time() maps real seconds from the start of the
// bout to plan seconds.

#include <vector>

#include "core/base/seeded_rng.hpp"
#include "core/sim/sim_rollover.hpp"
#include "core/sim/sim_wearer.hpp"

namespace insoled::core {

// One stance of one foot, in plan seconds from the start of the bout. The first stance of each
// foot began before the bout (heel_strike_s < 0 is virtual) and the last never ends (foot_off_s = inf).
struct stance_interval {
  double heel_strike_s = 0;
  double foot_off_s = 0;
  double stance_s = 0;                   // nominal stance duration, for the roll-over phase
  double load_scale = 1;                 // stride-to-stride load variation of the whole foot
  site_array site_scale{1, 1, 1, 1, 1};  // ... and of each site (how the foot lands differs)
  // The swing that follows this stance: dragged (part of the sole keeps contact) and with what
  // load (N); where the contact is: the forefoot (shuffling, the contact rolling from the
  // metatarsal heads onto the toe as the leg swings through) or the heel (a pivot in a turn).
  bool dragged_after = false;
  double drag_load_n = 0;
  bool pivot_on_heel = false;
  bool slide_flat = false;  // ... or the whole sole sliding flat (wearer::shuffled_turns)
  bool turning = false;     // a step of a turn (shorter, pivoting, COP rotated)
};

// A stretch of real time in which the plan runs at `rate` (< 1): a slowed weight transfer in a
// turn, or (hesitation) a near stop with the weight shifting between the feet while the trunk
// keeps moving (walking by the motion-capture rule).
struct time_warp {
  double plan_s = 0;      // plan time where the stretch begins
  double real_s = 0;      // real time where it begins
  double duration_s = 0;  // real length
  double rate = 1;        // plan seconds per real second inside
  bool hesitation = false;
  double sway_period_s = 0.5;  // hesitation: period of the weight shifting between the feet
  double sway_share = 0;       // ... and its amplitude, as a fraction of each foot's load
};

struct walk_plan {
  foot_side first_swing = foot_side::left;
  double apa_end_s = 0;  // APA runs from 0 to here; the first foot-off follows
  double first_foot_off_s = 0;
  double last_heel_strike_s = 0;
  double label_start_s = 0;  // trunk starts to move: walking from here ...
  double label_end_s = 0;    // ... until the trunk is at rest
  double end_s = 0;          // the bout is over, the wearer stands quietly (plan time)
  double settle_s = 0.4;     // time to blend from the last stance into quiet standing
  double speed_mps = 0;
  double cycle_s = 0;
  int steps = 0;  // heel strikes in the bout
  int turns = 0;
  int hesitations = 0;
  std::array<std::vector<stance_interval>, 2> stances;  // [left, right], in time order
  std::array<rollover_profile, 2> profile;              // per foot
  std::vector<time_warp> warps;                         // in time order, not overlapping

  // Real length of the bout (s).
  double duration_s() const;
};

// Plan time at real time t_s (both from the start of the bout), and the warp t_s is in (or null).
double plan_time(const walk_plan& p, double t_s, const time_warp** inside = nullptr);

// turn_every_m: distance between turns (0 = a straight walk, as in the paper's trials).
// REQUIRES: distance_m > 0, speed_scale > 0, turn_every_m >= 0.
walk_plan make_walk_plan(const wearer& w, double distance_m, double speed_scale, seeded_rng& rng,
                         double turn_every_m = 0);

}  // namespace insoled::core
