#pragma once
// The third state, off feet (METHOD.md section 5): a load far below the wearer's standing load
// (sitting, lying, insoles not worn). Decided before standing/walking, from GRF alone.

namespace insoled::core {

struct off_feet_params {
  // The wearer's typical standing load: the median GRF (all ten forces) of reference-standing
  // samples in the training data, in N. 0 switches the rule off.
  double standing_load_n = 0;
  // Off feet iff GRF < fraction * standing_load_n. Single support in walking carries about the
  // standing load on one foot, so 0.25 leaves walking alone while sitting (feet resting, a few N)
  // falls below it.
  double fraction = 0.25;

  double threshold_n() const { return fraction * standing_load_n; }
};

// True when a sample with total force `grf_n` (N) is off feet under `p`.
inline bool is_off_feet(const off_feet_params& p, double grf_n) {
  return p.standing_load_n > 0 && grf_n < p.threshold_n();
}

}  // namespace insoled::core
