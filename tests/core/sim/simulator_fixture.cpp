#include "tests/core/sim/simulator_fixture.hpp"

#include <algorithm>

namespace insoled::test {

std::vector<sim_trial_data> simulate_cohort(core::sim_group g, int subjects, int trials,
                                            const core::measurement_params& m) {
  std::vector<sim_trial_data> out;
  for (const auto& w : core::make_cohort(g, subjects, 42)) {
    for (int k = 1; k <= trials; ++k) {
      sim_trial_data d{w, {}, {}};
      auto sim = core::make_trial_simulator(w, k, 42, m);
      core::factor_stream fs(core::make_sensor_geometry(w.height_m), 100);
      while (!sim.done()) {
        d.samples.push_back(sim.next());
        d.factors.push_back(fs.push(d.samples.back().force_n));
      }
      out.push_back(std::move(d));
    }
  }
  return out;
}

double tam_threshold_n(const std::vector<sim_trial_data>& data) {
  double lo = 1e9, hi = 0;
  for (const auto& d : data)
    for (const auto& f : d.factors) {
      lo = std::min({lo, f.grf_l_n, f.grf_r_n});
      hi = std::max({hi, f.grf_l_n, f.grf_r_n});
    }
  return lo + 0.10 * (hi - lo);
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

double histogram_mode(const std::vector<double>& v, double lo, double hi, int bins) {
  std::vector<int> n(static_cast<std::size_t>(bins), 0);
  for (double x : v)
    if (x >= lo && x < hi) ++n[static_cast<std::size_t>((x - lo) / (hi - lo) * bins)];
  const auto i = std::max_element(n.begin(), n.end()) - n.begin();
  return lo + (static_cast<double>(i) + 0.5) * (hi - lo) / bins;
}

}  // namespace insoled::test
