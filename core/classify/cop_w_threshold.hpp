#pragma once
// The COP_W threshold method (eq. 15, METHOD.md section 3): walking iff COP_W >= COP_W.TH, with
// COP_W.TH where the standing and walking histograms of COP_W cross (the paper's Fig. 4).

#include <span>
#include <string_view>

#include "core/classify/classifier.hpp"

namespace insoled::core {

// COP_W.TH (deg/s) from labelled values: both histograms share bins on [0, the 99.5th percentile
// of all values], each normalised to sum 1; the threshold is the first crossing above the standing
// mode where the walking share overtakes the standing share, interpolated between bin centres
// (the middle of the run when the two are equal over several bins, e.g. both empty).
// REQUIRES: neither span is empty.
double fit_cop_w_threshold(std::span<const double> standing_cop_w_deg_s, std::span<const double> walking_cop_w_deg_s);

class cop_w_classifier final : public classifier {
 public:
  explicit cop_w_classifier(double threshold_deg_s) : threshold_deg_s_(threshold_deg_s) {}
  classification classify(const factor_values& f) override {
    return f.cop_w_deg_s >= threshold_deg_s_ ? classification{state::walking, 1.0}  // eq. 15
                                             : classification{state::standing, 0.0};
  }
  void reset() override {}
  std::string_view name() const override { return "cop_w"; }

 private:
  double threshold_deg_s_;
};

}  // namespace insoled::core
