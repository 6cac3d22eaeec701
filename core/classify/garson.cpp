#include "core/classify/garson.hpp"

#include <cassert>
#include <cmath>

namespace insoled::core {

std::array<double, ann_input_count> garson_importance(const ann_network& net) {
  assert(net.well_formed());
  std::array<double, ann_input_count> ri{};
  double total = 0;
  for (Eigen::Index j = 0; j < net.w1.rows(); ++j) {
    double col = 0;  // sum_i c_ij
    for (std::size_t i = 0; i < ann_input_count; ++i) col += std::abs(net.w1(j, i)) * std::abs(net.w2[j]);
    if (col == 0) continue;
    for (std::size_t i = 0; i < ann_input_count; ++i) {
      const double r = std::abs(net.w1(j, i)) * std::abs(net.w2[j]) / col;  // eq. 16
      ri[i] += r;
      total += r;
    }
  }
  if (total > 0)
    for (double& v : ri) v /= total;
  return ri;
}

}  // namespace insoled::core
