// ANN training on 500,000 samples (target < 10 s on one core) and streaming ANN classification
// (target >= 10 M samples/s per core).
#include <cstdint>

#include <benchmark/benchmark.h>

#include "core/classify/ann.hpp"
#include "core/classify/ann_training.hpp"
#include "core/classify/make_classifier.hpp"
#include "core/classify/run_bridge.hpp"

namespace {

using namespace insoled::core;

// Constructed samples: walking iff COP_W is high, the other inputs noise of realistic size.
void make_samples(std::size_t n, Eigen::MatrixXf& x, Eigen::VectorXf& y) {
  x.resize(10, static_cast<Eigen::Index>(n));
  y.resize(static_cast<Eigen::Index>(n));
  unsigned s = 12345;
  const auto u = [&s] {
    s = s * 1664525u + 1013904223u;
    return static_cast<float>(s >> 8) / 16777216.0f;
  };
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    const bool walk = (c / 700) % 2 == 1;  // 7 s episodes
    x(0, c) = 40 + 40 * u();
    for (Eigen::Index i = 1; i < 7; ++i) x(i, c) = 0.3f * u() - 0.15f;
    x(7, c) = 50 * u() - 25;
    x(8, c) = 200 * u() - 100;
    x(9, c) = walk ? 150 + 800 * u() : 120 * u();
    y[c] = walk ? 1.0f : 0.0f;
  }
}

void bm_ann_training_500k(benchmark::State& st) {
  Eigen::MatrixXf x, vx;
  Eigen::VectorXf y, vy;
  make_samples(500000, x, y);
  make_samples(50000, vx, vy);
  std::size_t epochs = 0;
  for (auto _ : st) {
    const auto r = train_ann(x, y, vx, vy, ann_training_options{});
    epochs = r.epochs_run;
    benchmark::DoNotOptimize(r.net.b2);
  }
  st.counters["epochs"] = static_cast<double>(epochs);
  st.SetItemsProcessed(st.iterations() * 500000);
}
BENCHMARK(bm_ann_training_500k)->Unit(benchmark::kSecond)->Iterations(1);

// A network trained briefly on 4096 constructed samples, and those samples as factor_values
// with the total load of sample k given by `grf_n(k, constructed GRF)`.
struct bench_inputs {
  ann_network net;
  std::vector<factor_values> f;
};

template <class GrfFn>
bench_inputs make_inputs(GrfFn grf_n) {
  Eigen::MatrixXf x, vx;
  Eigen::VectorXf y, vy;
  make_samples(4096, x, y);
  ann_training_options opt;
  opt.max_epochs = 2;
  bench_inputs in{train_ann(x, y, vx, vy, opt).net, std::vector<factor_values>(4096)};
  for (std::size_t k = 0; k < in.f.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    const float load = grf_n(k, x(0, i));
    in.f[k] = {load,    load / 2, load / 2, x(1, i), x(2, i), x(3, i),
               x(4, i), x(5, i),  x(6, i),  x(7, i), x(8, i), x(9, i)};
  }
  return in;
}

// One decision per iteration, cycling through the inputs.
template <class Classifier>
void classify_each(benchmark::State& st, Classifier& c, const std::vector<factor_values>& f) {
  std::size_t k = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(c.classify(f[k]));
    k = (k + 1) & 4095;
  }
  st.SetItemsProcessed(st.iterations());
}

void bm_ann_streaming_classify(benchmark::State& st) {
  const auto in = make_inputs([](std::size_t, float grf_n) { return grf_n; });
  ann_classifier c(in.net);
  classify_each(st, c, in.f);
}
BENCHMARK(bm_ann_streaming_classify);

// What the daemon calls per sample: make_classifier's ANN with the off-feet rule learning the
// wearer's load (1 s blocks, the last 600 kept: a partial sort of 600 values once a second) and
// the causal post-filter; the loads alternate between 7 s of standing at 70 N, walking at 52 N
// and sitting at 15 N.
void bm_model_classifier_ann(benchmark::State& st) {
  const auto in = make_inputs([](std::size_t k, float) {
    return (k / 700) % 3 == 0 ? 70.0f : (k / 700) % 3 == 1 ? 52.0f : 15.0f;
  });
  model m;
  m.ann = in.net;
  m.off_feet = {78.7, 0.5, 100};
  m.off_feet.learn_blocks = 600;
  auto c = make_classifier(m, classifier_method::ann);
  classify_each(st, *c, in.f);
}
BENCHMARK(bm_model_classifier_ann);

// The post-filter's bridge (core/classify/run_bridge.hpp) at 60 samples, confirmed by 10, with and without
// the stop advance, the step veto and the step gate, over a walk with a double-support pause every
// 0.5 s, a stop every 10 s and a step every 0.5 s, of the feet in turn (so each 3 s stop is stepping
// in place: held by the veto for 2 s and turned walking to its last step, core/classify/step_veto.hpp;
// the gate passes every walking decision, a step being never more than 0.5 s away): one decision
// in, and those now final out, per iteration.
void bm_run_bridge_60(benchmark::State& st) {
  std::vector<state> in(4096);
  for (std::size_t k = 0; k < in.size(); ++k)
    in[k] = (k % 1000) < 300 ? state::standing : (k % 50) < 20 ? state::standing : state::walking;
  // The default models' bridge.
  run_bridge b(60, 10, static_cast<std::size_t>(st.range(0)), static_cast<std::size_t>(st.range(1)),
               static_cast<std::size_t>(st.range(2)), static_cast<std::size_t>(st.range(3)));
  std::size_t k = 0;
  for (auto _ : st) {
    b.push(in[k], k % 50 != 0 ? std::uint8_t{0} : (k / 50) % 2 ? step_right : step_left);
    while (b.ready()) benchmark::DoNotOptimize(b.pop());
    k = (k + 1) & 4095;
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(bm_run_bridge_60)
    ->ArgNames({"stop_advance", "step_veto", "gate_back", "gate_ahead"})
    ->Args({0, 0, 0, 0})
    ->Args({60, 0, 0, 0})       // 60: the patient COP_W
    ->Args({0, 200, 0, 0})      // 200: the default models' step veto
    ->Args({0, 200, 150, 50});  // and their step gate (1.5 s back, 0.5 s ahead)

}  // namespace
