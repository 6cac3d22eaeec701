#pragma once
// The heel-to-toe roll-over of one foot in stance: the load on each of the five sites as a
// function of the stance phase (0 = heel strike, 1 = foot-off). Each site carries one smooth bump;
// heel and cuboid peak in loading response, the metatarsal heads and the toe in push-off, so the
// foot's sum has the double hump of the vertical GRF.

#include "core/sim/sim_wearer.hpp"

namespace insoled::core {

struct site_bump {
  double on = 0, peak = 0.5, off = 1;  // stance phases, on < peak < off (on may be < 0)
  double amplitude = 0;                // peak load, as a fraction of the standing load
};

using rollover_profile = std::array<site_bump, sensors_per_foot>;

// The profile of a healthy foot, fitted to the real gaitpdb controls (onset order heel, cuboid,
// 5th and 1st metatarsal, toe; peaks 0.26..0.38 of the quiet-standing sum).
const rollover_profile& healthy_rollover();
// A flat-foot contact (heel and forefoot land together), for the affected foot of a patient.
const rollover_profile& flat_foot_rollover();
// The mix (1 - flat) healthy + flat flat-foot.
rollover_profile mix_rollover(double flat);

// Load of one site at stance phase `phase` (outside [on, off]: 0), fraction of standing load.
double bump_load(const site_bump& b, double phase);

}  // namespace insoled::core
