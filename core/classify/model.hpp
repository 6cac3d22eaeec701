#pragma once
// Everything a classifier needs, as data (METHOD.md section 3: thresholds and weights differ per
// group or wearer, so they are loaded from files, never constants in code), and how it was made.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/classify/ann.hpp"
#include "core/classify/evaluation.hpp"
#include "core/classify/force_augmentation.hpp"
#include "core/classify/off_feet.hpp"
#include "core/classify/post_filter.hpp"
#include "core/classify/tam.hpp"
#include "core/signal/factors.hpp"

namespace insoled::core {

inline constexpr int model_version = 1;  // of the model file format

// One row of a model's report: a method's figures on one data set.
struct model_report {
  std::string data;       // e.g. "test: 80 simulated healthy trials", "real: gaitpdb-ga"
  std::string method;     // "tam", "cop_w" or "ann"
  bool filtered = false;  // whether the post-filter was used (false = the paper's method)
  evaluation_summary result;
};

// How the ANN's training recordings were augmented (training_options), so that a model file says
// what its network has seen.
struct ann_augmentation_record {
  double grf_gain_spread = 0;  // training_options::grf_gain_spread
  force_augmentation forces;   // training_options::ann_force_augmentation
  double share = 0;            // training_options::ann_force_augmentation_share
  bool adds = false;           // training_options::ann_force_augmentation_adds

  bool operator==(const ann_augmentation_record&) const = default;
};

struct training_provenance {
  std::vector<std::string> data;  // the recordings or folders named to `insoled train`
  std::uint64_t seed = 0;
  double test_fraction = 0;  // share of recordings held out for the test
  std::vector<std::string> train_recordings, validation_recordings, test_recordings;
  std::string date_utc;        // ISO 8601, given by the caller (core has no clock)
  std::size_t ann_epochs = 0;  // epochs run; best epoch below
  std::size_t ann_best_epoch = 0;
  std::optional<ann_augmentation_record> ann_augmentation;  // absent in files from before it was kept
  std::vector<model_report> reports;
};

struct model {
  std::string group;      // "healthy", "patient" or "mixed" (trained on both)
  factor_params factors;  // COP_W window, contact threshold, optional COP low-pass
  off_feet_params off_feet;
  tam_params tam;                    // eq. 14
  double cop_w_threshold_deg_s = 0;  // COP_W.TH of eq. 15
  // The factors the COP_W threshold reads (factors_of in make_classifier.hpp). A noisy insole
  // needs a strong COP low-pass for COP_W to separate the states at all, while the ANN, which
  // also sees GRF and the COP itself, does not, and the low-pass's group delay (some 75 ms at
  // 3 Hz) would make it late; so the two may differ. Same as `factors` unless trained apart.
  factor_params cop_w_factors;
  ann_network ann;
  // Post-filters chosen on the validation recordings (off unless one raises the validation mean
  // accuracy); the paper's unfiltered methods stay available beside them.
  post_filter_params tam_filter, cop_w_filter, ann_filter;
  training_provenance provenance;
};

}  // namespace insoled::core
