// The sensor-fault guard (core/signal/sensor_fault_guard.hpp) per sample, the cost it adds to the
// daemon's real-time path: over a simulated walk (strides, so the detector judges cycles), sound,
// and with the left heel dead (declared within seconds, then substituted on every sample).
#include <vector>

#include <benchmark/benchmark.h>

#include "core/insole/calibration.hpp"
#include "core/signal/sensor_fault_guard.hpp"
#include "core/sim/sim_trial.hpp"

namespace {

using namespace insoled::core;

std::vector<force_array> walk_loads(bool dead_heel) {
  const auto cohort = make_cohort(sim_group::healthy, 1, 3);
  trial_params p;
  p.distance_m = 40;
  p.turn_every_m = 10;
  const auto rec = simulate_trial(cohort.front(), 1, 3, clean_insole(), p);
  std::vector<force_array> out;
  for (const auto& s : rec.samples) {
    out.push_back(s.force_n);
    if (dead_heel) out.back()[4] = 0;
  }
  return out;
}

void bm_sensor_fault_guard(benchmark::State& st) {
  const auto loads = walk_loads(st.range(0) != 0);
  sensor_fault_guard guard(calibration{}.full_scale_n(), 100);
  std::size_t i = 0;
  for (auto _ : st) {
    force_array f = loads[i];
    benchmark::DoNotOptimize(guard.apply(f));
    benchmark::DoNotOptimize(f);
    if (++i == loads.size()) i = 0;
  }
  st.SetItemsProcessed(st.iterations());
  st.counters["faulty"] = static_cast<double>(faulty_mask(guard.faults()));
}
BENCHMARK(bm_sensor_fault_guard)->ArgName("dead_heel")->Arg(0)->Arg(1);

}  // namespace
