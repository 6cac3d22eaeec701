// The simulator: a day at home (8.64 million samples) must take < 10 s on one core, and a real-time
// 100 Hz stream < 1 % of a core (per-sample cost < 100 us).
#include <benchmark/benchmark.h>

#include "core/sim/sim_day.hpp"
#include "core/sim/sim_link.hpp"
#include "core/sim/sim_trial.hpp"

namespace {

using namespace insoled::core;

wearer bench_wearer(sim_group g) {
  seeded_rng rng(1);
  return make_wearer(g, "B01", rng);
}

// Per sample of a day at home, measurement included (what `simulate day` computes per row).
void bm_day_sample(benchmark::State& st) {
  const auto w = bench_wearer(st.range(0) ? sim_group::patient : sim_group::healthy);
  simulator sim(w, make_day_source(w), clean_insole(), 1);
  for (auto _ : st) benchmark::DoNotOptimize(sim.next().adc);
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(bm_day_sample)->Arg(0)->Arg(1);

// A whole simulated day: 24 h x 3600 s x 100 Hz = 8.64 million samples.
void bm_whole_day(benchmark::State& st) {
  const auto w = bench_wearer(sim_group::healthy);
  for (auto _ : st) {
    simulator sim(w, make_day_source(w), clean_insole(), 2, 100, 8'640'000);
    std::uint64_t walking = 0;
    while (!sim.done()) walking += sim.next().state == 1;
    benchmark::DoNotOptimize(walking);
  }
  st.SetItemsProcessed(st.iterations() * 8'640'000);
}
BENCHMARK(bm_whole_day)->Unit(benchmark::kSecond)->Iterations(1);

// The stream's per-sample work: simulate, fault injection, encode a binary frame.
void bm_stream_sample(benchmark::State& st) {
  const auto w = bench_wearer(sim_group::healthy);
  simulator sim(w, make_day_source(w), noisy_insole(), 3);
  simulated_link link(sim, wire_format::binary, *parse_link_fault_spec("bluetooth", nullptr), 3);
  for (auto _ : st) benchmark::DoNotOptimize(link.next_bytes().size());
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(bm_stream_sample);

// One trial of the paper's protocol, as `simulate trials` writes (without the file).
void bm_trial(benchmark::State& st) {
  const auto w = bench_wearer(sim_group::patient);
  int k = 0;
  for (auto _ : st) benchmark::DoNotOptimize(simulate_trial(w, ++k, 1).samples.size());
}
BENCHMARK(bm_trial)->Unit(benchmark::kMillisecond);

}  // namespace
