#pragma once
// Evaluation figures (METHOD.md section 4) as JSON: the output of `insoled evaluate --json` and the
// reports inside a model file.

#include <string>
#include <vector>

#include "core/classify/evaluation.hpp"

namespace insoled::config {

struct method_result {
  std::string method;     // "tam", "cop_w" or "ann"
  bool filtered = false;  // whether the model's post-filter was used
  core::evaluation_summary result;
};

// One JSON object on one line:
// {"methods": {"tam": {"standing": 0.98, "walking": 0.97, "mean": 0.975, "off_feet": null,
//   "delay_start_ms": {"mean": -11.8, "sd": 7.8, "count": 12}, "delay_stop_ms": {...},
//   "missed": 0, "missed_start": 0, "missed_stop": 0, "filtered": false, "standing_samples": N,
//   "walking_samples": N, "off_feet_samples": N}, ...}, "samples": N, "recordings": K}
// Accuracies are fractions; null where the reference has no sample of that state.
// REQUIRES: methods not empty (samples and recordings are taken from the first).
std::string evaluation_json(const std::vector<method_result>& methods);

}  // namespace insoled::config
