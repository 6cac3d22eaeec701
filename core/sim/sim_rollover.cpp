#include "core/sim/sim_rollover.hpp"

#include <cmath>
#include <numbers>

namespace insoled::core {

namespace {

// Fitted to the stance-phase profile of the real gaitpdb controls (per decile of stance: heel
// highest at heel strike and gone by 85 %, cuboid peaking at 60 %, metatarsal heads at 80 %, toe at
// 87 %; the foot's sum climbs to its push-off peak at 70 %; walking sum about 0.9 of standing).
// An onset before 0 means the site is already loaded at heel strike. Each stride scales each site
// by its own random factor (walk plan), so per-stride peaks spread as in the real data.
//                              on     peak   off    amplitude   (site order toe..heel)
constexpr rollover_profile healthy{{{0.10, 0.87, 1.00, 0.23},
                                    {0.00, 0.78, 1.00, 0.34},
                                    {-0.05, 0.80, 0.99, 0.30},
                                    {-0.15, 0.60, 0.92, 0.25},
                                    {-0.02, 0.05, 0.85, 0.31}}};
constexpr rollover_profile flat{{{0.05, 0.85, 1.00, 0.18},
                                 {-0.05, 0.70, 0.98, 0.30},
                                 {-0.10, 0.70, 0.97, 0.28},
                                 {-0.20, 0.45, 0.90, 0.28},
                                 {-0.02, 0.15, 0.70, 0.22}}};

}  // namespace

const rollover_profile& healthy_rollover() { return healthy; }
const rollover_profile& flat_foot_rollover() { return flat; }

rollover_profile mix_rollover(double f) {
  rollover_profile p;
  for (std::size_t k = 0; k < sensors_per_foot; ++k) {
    const auto& a = healthy[k];
    const auto& b = flat[k];
    p[k] = {a.on + f * (b.on - a.on), a.peak + f * (b.peak - a.peak), a.off + f * (b.off - a.off),
            a.amplitude + f * (b.amplitude - a.amplitude)};
  }
  return p;
}

double bump_load(const site_bump& b, double phase) {
  constexpr double half_pi = std::numbers::pi / 2;
  if (phase <= b.on || phase >= b.off) return 0;
  if (phase < b.peak) {
    const double s = std::sin(half_pi * (phase - b.on) / (b.peak - b.on));
    return b.amplitude * s * s;
  }
  const double c = std::cos(half_pi * (phase - b.peak) / (b.off - b.peak));
  return b.amplitude * c * c;
}

}  // namespace insoled::core
