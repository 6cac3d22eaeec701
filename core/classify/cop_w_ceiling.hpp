#pragma once
// An upper bound on what the single-threshold COP_W method (eq. 15) with the post-filter parts of
// core/classify/post_filter.hpp can score on a set of labelled recordings: the threshold, the COP_W factors
// and the post-filter are all chosen on those same recordings (an oracle). It is not a way to fit
// a model (that would be tuning to the test set); it answers "can any setting of this method's
// knobs reach a target on this data", so that a shortfall can be told from a bad fit.

#include <span>
#include <vector>

#include "core/classify/evaluation.hpp"
#include "core/classify/model.hpp"
#include "core/classify/post_filter.hpp"
#include "core/recording/recording.hpp"
#include "core/signal/factors.hpp"

namespace insoled::core {

struct cop_w_ceiling_point {
  factor_params factors;       // the COP_W threshold's factors (model::cop_w_factors)
  double threshold_deg_s = 0;  // COP_W.TH
  post_filter_params filter;   // the post-filter, bridge included
  evaluation_summary result;   // its figures on the recordings (mean = mean accuracy)
};

struct cop_w_ceiling_options {
  std::vector<factor_params> factor_grid;       // each is searched; REQUIRES: not empty
  std::vector<post_filter_params> filter_grid;  // each is searched; REQUIRES: not empty
  // Thresholds: a geometric grid from lo to hi (deg/s, for window_n = 10; scaled by
  // window_n / 10 for other windows) with ratio `coarse_ratio`, then around the best one (over
  // one coarse step either side) with ratio `fine_ratio`. REQUIRES: 0 < lo < hi, ratios > 1.
  double lo_deg_s = 15, hi_deg_s = 800;
  double coarse_ratio = 1.12, fine_ratio = 1.01;
};

// The best point of each factor setting of the grid (in grid order), by mean accuracy of the
// COP_W method with `m`'s off-feet rule. Ties keep the first point found. REQUIRES: every
// recording has height_m.
std::vector<cop_w_ceiling_point> cop_w_ceiling(const model& m, std::span<const recording> recordings,
                                               const cop_w_ceiling_options& options);

}  // namespace insoled::core
