#include "core/classify/tam.hpp"

#include <algorithm>
#include <cassert>

namespace insoled::core {

tam_params fit_tam(std::span<const factor_values> calibration) {
  assert(!calibration.empty());
  double l_min = calibration.front().grf_l_n, l_max = l_min;
  double r_min = calibration.front().grf_r_n, r_max = r_min;
  for (const auto& f : calibration) {
    l_min = std::min(l_min, f.grf_l_n);
    l_max = std::max(l_max, f.grf_l_n);
    r_min = std::min(r_min, f.grf_r_n);
    r_max = std::max(r_max, f.grf_r_n);
  }
  return {l_min + 0.10 * (l_max - l_min), r_min + 0.10 * (r_max - r_min)};  // eq. 14
}

classification tam_classifier::classify(const factor_values& f) {
  const bool swing = f.grf_l_n < params_.left_th_n || f.grf_r_n < params_.right_th_n;
  return swing ? classification{state::walking, 1.0} : classification{state::standing, 0.0};
}

}  // namespace insoled::core
