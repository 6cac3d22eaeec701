#pragma once
// Seeded cohorts shared by the simulator tests: small enough to run in well under a second,
// large enough for the realism numbers to be stable.

#include <vector>

#include "core/signal/factors.hpp"
#include "core/sim/sim_trial.hpp"

namespace insoled::test {

struct sim_trial_data {
  core::wearer wearer;
  std::vector<core::sim_sample> samples;
  std::vector<core::factor_values> factors;
};

// n subjects x k trials of a group, seed 42 (clean insole unless given).
std::vector<sim_trial_data> simulate_cohort(core::sim_group g, int subjects, int trials,
                                            const core::measurement_params& m = core::clean_insole());

// TAM threshold of METHOD.md eq. 14 over the per-foot sums of all trials.
double tam_threshold_n(const std::vector<sim_trial_data>& data);

// The value at quantile q (0..1) of v (copied and sorted).
double quantile(std::vector<double> v, double q);
// The centre of the fullest of `bins` equal bins over [lo, hi).
double histogram_mode(const std::vector<double>& v, double lo, double hi, int bins);

}  // namespace insoled::test
