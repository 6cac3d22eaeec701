#pragma once
// The paper's trial (section 2.3): stand for a time of the wearer's choosing, walk 5 m at a
// self-selected speed, stop at the mark, stand. Cohorts of wearers with K trials each.

#include <memory>
#include <string>
#include <vector>

#include "core/sim/simulator.hpp"

namespace insoled::core {

struct trial_params {
  double distance_m = 5.0;
  double turn_every_m = 0;  // 0: the paper's straight walk; else a turn after every so many metres
  double stand_before_min_s = 2.5, stand_before_max_s = 6.0;
  double stand_after_min_s = 2.5, stand_after_max_s = 5.0;
};

// stand, walk distance_m, stand; then over.
std::unique_ptr<activity_source> make_trial_source(const trial_params& p = {});

// One cohort: N wearers of a group, drawn from `seed`. Subject names are "<H|P|D><nn>" (H01, P03;
// D for Parkinsonian patients). `kind` (patients only): hemiparetic (the default, the same cohort
// as before patient types existed), parkinsonian, or mixed (odd subjects hemiparetic, even ones
// Parkinsonian, drawn from a stream of their own).
std::vector<wearer> make_cohort(sim_group group, int subjects, std::uint64_t seed,
                                patient_type kind = patient_type::hemiparetic);

// The simulator of trial k (1-based) of wearer w of a cohort drawn with `seed`. Deterministic:
// the same (seed, subject, k) always gives the same trial.
simulator make_trial_simulator(const wearer& w, int trial, std::uint64_t seed,
                               const measurement_params& m = clean_insole(), const trial_params& p = {});

// The whole trial as a recording (header with `# trial: k`). A trial is some 10-30 s.
recording simulate_trial(const wearer& w, int trial, std::uint64_t seed, const measurement_params& m = clean_insole(),
                         const trial_params& p = {});

}  // namespace insoled::core
