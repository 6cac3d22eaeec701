// Streaming factors (METHOD.md section 1): samples per second on one core.
#include <vector>

#include <benchmark/benchmark.h>

#include "core/signal/factors.hpp"

namespace {

using namespace insoled::core;

// A few seconds of varied loads, replayed in a loop so the benchmark measures the factor code,
// not a generator.
std::vector<force_array> make_loads() {
  std::vector<force_array> loads(4096);
  std::uint32_t x = 7;
  for (auto& f : loads)
    for (auto& v : f) {
      x = x * 1664525u + 1013904223u;
      v = static_cast<double>(x >> 22) / 40.0;  // 0..25 N, with unloaded sensors now and then
    }
  return loads;
}

void bm_factor_stream(benchmark::State& st) {
  const auto loads = make_loads();
  factor_params p;
  p.lowpass_hz = st.range(0) ? 6.0 : 0.0;
  p.swing_zero_ratio = st.range(1) ? 0.3 : 0.0;  // the default models' swing zero
  factor_stream s(make_sensor_geometry(1.70), 100, p);
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(s.push(loads[i]).cop_w_deg_s);
    i = (i + 1) & (loads.size() - 1);
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(bm_factor_stream)->ArgNames({"lowpass", "swing_zero"})->Args({0, 0})->Args({1, 0})->Args({0, 1});

}  // namespace
