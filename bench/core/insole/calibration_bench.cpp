// Calibration of one ten-sensor frame from counts to newtons.
#include <benchmark/benchmark.h>

#include "core/insole/calibration.hpp"

namespace {

void bm_calibrate_frame(benchmark::State& st) {
  insoled::core::calibration cal;
  insoled::core::adc_array adc{100, 900, 1700, 2500, 3300, 120, 950, 1750, 2550, 3350};
  for (auto _ : st) {
    adc[0] = static_cast<std::uint16_t>((adc[0] + 1) & 0x0fff);
    benchmark::DoNotOptimize(cal.to_newtons(adc));
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(bm_calibrate_frame);

}  // namespace
