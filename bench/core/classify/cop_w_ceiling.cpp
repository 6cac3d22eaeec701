// The oracle ceiling of the single-threshold COP_W method (core/classify/cop_w_ceiling.hpp) on a model's
// held-out test recordings: for each COP low-pass and window given, the best mean accuracy any
// threshold and post-filter of the grid reaches, chosen on the test recordings themselves. An
// analysis program, not part of the daemon; plain output, one line per factor setting.
//   usage: cop_w_ceiling MODEL.json LOWPASS_HZ,... WINDOW_N,...
//   e.g.   cop_w_ceiling /tmp/p.json 1.5,2,3 10,20
// The model's provenance names the test recordings (paths as given to `insoled train`).
#include "core/classify/cop_w_ceiling.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

#include "config/model_file.hpp"
#include "core/recording/recording_reader.hpp"

using namespace insoled;

namespace {

std::vector<double> numbers(const std::string& list) {
  std::vector<double> out;
  std::stringstream in(list);
  for (std::string x; std::getline(in, x, ',');) out.push_back(std::stod(x));
  return out;
}

}  // namespace

int main(int argc, char** argv) try {
  if (argc != 4) {
    std::fprintf(stderr, "usage: cop_w_ceiling MODEL.json LOWPASS_HZ,... WINDOW_N,...\n");
    return 2;
  }
  const core::model m = config::load_model(argv[1]);
  std::vector<core::recording> recs;
  for (const auto& name : m.provenance.test_recordings) recs.push_back(core::read_recording(name));
  core::cop_w_ceiling_options o;
  for (double hz : numbers(argv[2]))
    for (double n : numbers(argv[3])) {
      core::factor_params f = m.cop_w_factors;
      f.lowpass_hz = hz;
      f.window_n = static_cast<std::size_t>(n);
      o.factor_grid.push_back(f);
    }
  // Minimum durations as the training grid and beyond; no bridge, and bridges of 0.3, 0.6 (the
  // default) and 1.0 s, each confirmed by 0.1 s.
  for (std::size_t bridge : {0, 30, 60, 100})
    for (std::size_t d : {1, 2, 3, 5, 10, 20, 30})
      o.filter_grid.push_back({0.0, d, bridge, bridge > 0 ? std::size_t{10} : std::size_t{0}});
  std::printf("%zu test recordings of %s; threshold, factors and post-filter chosen on them (oracle)\n", recs.size(),
              argv[1]);
  for (const auto& p : core::cop_w_ceiling(m, recs, o))
    std::printf(
        "low-pass %.1f Hz, window %zu: best mean %.2f %% (standing %.2f, walking %.2f) at COP_W.TH %.1f deg/s, "
        "min duration %zu, bridge %zu\n",
        p.factors.lowpass_hz, p.factors.window_n, 100 * p.result.mean, 100 * p.result.standing, 100 * p.result.walking,
        p.threshold_deg_s, p.filter.min_duration_samples, p.filter.bridge_samples);
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "cop_w_ceiling: %s\n", e.what());
  return 1;
}
