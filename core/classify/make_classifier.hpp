#pragma once
// The classifiers the daemon runs: a model and a method name in, a streaming classifier out that
// applies, in order, the model's off-feet rule (METHOD.md section 5), the method, and (unless
// asked not to) the method's post-filter from the model.

#include <memory>
#include <span>
#include <vector>

#include "core/classify/classifier.hpp"
#include "core/classify/method.hpp"
#include "core/classify/model.hpp"

namespace insoled::core {

// REQUIRES: m.ann.well_formed() for the ANN.
// The returned classifier copies what it needs from `m`. `filtered` = false gives the paper's
// unfiltered method (off feet still applied).
std::unique_ptr<classifier> make_classifier(const model& m, classifier_method method);
std::unique_ptr<classifier> make_classifier(const model& m, classifier_method method, bool filtered);

// The factor parameters `method` reads: m.cop_w_factors for COP_W, m.factors otherwise.
const factor_params& factors_of(const model& m, classifier_method method);

// The post-filter of `method` in `m` (tam_filter, cop_w_filter or ann_filter); training sets it
// through the second form.
const post_filter_params& filter_of(const model& m, classifier_method method);
post_filter_params& filter_of(model& m, classifier_method method);

// Classifies every sample of a recording with a fresh classifier of `method`: the same streaming
// code as the daemon over the batch factors (compute_factors with factors_of), the post-filter's
// bridge (core/classify/run_bridge.hpp) included when `filtered`; the classifier is reset, and the bridge
// finished, at each gap in the samples. REQUIRES: rec.header.height_m is set.
std::vector<state> classify_recording(const model& m, classifier_method method, bool filtered, const recording& rec);
// The same over factors already computed with factors_of(m, method). REQUIRES: factors.size() ==
// samples. `released_at` (optional): for each sample, how many samples had been pushed when its
// decision came out (its lag is released_at[i] - i - 1 samples; the live pipeline's is the same).
std::vector<state> classify_recording(const model& m, classifier_method method, bool filtered, const recording& rec,
                                      std::span<const factor_values> factors,
                                      std::vector<std::size_t>* released_at = nullptr);

}  // namespace insoled::core
