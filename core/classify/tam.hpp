#pragma once
// TAM, the Timing Analysis Module threshold method (eq. 14, METHOD.md section 3): a foot whose
// force sum is below its GRF_TH is in swing, so the wearer walks; both feet at or above: standing.

#include <span>
#include <string_view>

#include "core/classify/classifier.hpp"

namespace insoled::core {

struct tam_params {
  double left_th_n = 0;   // GRF_TH of the left foot, N
  double right_th_n = 0;  // GRF_TH of the right foot, N
};

// eq. 14 per foot: GRF_TH = GRF_min + 0.10 (GRF_max - GRF_min), min and max of that foot's force
// sum over the calibration samples. REQUIRES: calibration is not empty.
tam_params fit_tam(std::span<const factor_values> calibration);

class tam_classifier final : public classifier {
 public:
  explicit tam_classifier(const tam_params& p) : params_(p) {}
  classification classify(const factor_values& f) override;
  void reset() override {}
  std::string_view name() const override { return "tam"; }

 private:
  tam_params params_;
};

}  // namespace insoled::core
