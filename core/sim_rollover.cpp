#include "core/sim_rollover.hpp"

#include <cmath>
#include <numbers>

namespace insoled::core {

namespace {

//                              on     peak   off    amplitude   (site order toe..heel)
constexpr rollover_profile healthy{{{0.25, 0.88, 1.00, 0.27},
                                    {0.12, 0.74, 0.98, 0.38},
                                    {0.08, 0.62, 0.95, 0.34},
                                    {0.02, 0.32, 0.78, 0.29},
                                    {0.00, 0.09, 0.60, 0.37}}};
constexpr rollover_profile flat{{{0.15, 0.80, 1.00, 0.22},
                                 {0.04, 0.55, 0.96, 0.34},
                                 {0.02, 0.50, 0.93, 0.31},
                                 {0.00, 0.25, 0.70, 0.31},
                                 {0.00, 0.20, 0.45, 0.24}}};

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
