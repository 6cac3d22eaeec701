#pragma once
// How accuracy is judged (METHOD.md section 4): per-state accuracy, off-feet accuracy, delays at
// the start and stop of walking, missed transitions. Samples without a reference (an empty reference) are
// classified by the caller but not scored here.

#include <cstddef>
#include <span>
#include <vector>

#include "core/recording/recording.hpp"

namespace insoled::core {

struct delay_summary {
  double mean_ms = 0;     // mean of (nearest predicted change - reference change); < 0 = early
  double sd_ms = 0;       // population SD
  std::size_t count = 0;  // reference changes that found a predicted change within +-1 s
};

// Accuracies are fractions in [0, 1], NaN when the reference has no sample of that state.
struct evaluation_summary {
  double standing = 0;  // share of reference-standing samples classified standing
  double walking = 0;   // share of reference-walking samples classified walking
  double mean = 0;      // mean of the two (the one present, when only one is)
  double off_feet = 0;  // share of reference-off-feet samples classified off feet
  std::size_t standing_samples = 0, walking_samples = 0, off_feet_samples = 0;
  delay_summary delay_start_ms;                   // standing -> walking
  delay_summary delay_stop_ms;                    // walking -> standing
  std::size_t missed_start = 0, missed_stop = 0;  // reference changes with no predicted one in 1 s
  std::size_t samples = 0;                        // every sample classified, scored or not
  std::size_t recordings = 0;

  std::size_t missed() const { return missed_start + missed_stop; }
};

// Accumulates recordings. A reference change is a pair of consecutive samples labelled standing
// and walking (in either order); its time is that of the second sample. A predicted change of the
// same direction is a pair of consecutive predictions standing -> walking (or back); the nearest
// one within +-1 s (inclusive) gives the delay.
class evaluation {
 public:
  // REQUIRES: predicted.size() == rec.samples.size().
  void add(const recording& rec, std::span<const state> predicted);
  evaluation_summary summary() const;

 private:
  std::size_t correct_[3] = {0, 0, 0};
  std::size_t total_[3] = {0, 0, 0};
  std::vector<double> start_ms_, stop_ms_;
  std::size_t missed_start_ = 0, missed_stop_ = 0;
  std::size_t samples_ = 0, recordings_ = 0;
};

}  // namespace insoled::core
