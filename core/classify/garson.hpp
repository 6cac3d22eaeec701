#pragma once
// Garson's relative importance of the ANN inputs (eq. 16, the paper's Fig. 10).

#include <array>

#include "core/classify/ann.hpp"

namespace insoled::core {

// RI_i for each input in ann_inputs order: c_ij = |w_ij| |v_j|, r_ij = c_ij / sum_i c_ij,
// RI_i = sum_j r_ij / sum_i sum_j r_ij. The RI sum to 1. A hidden node with all c_ij = 0 adds
// nothing. REQUIRES: net.well_formed().
std::array<double, ann_input_count> garson_importance(const ann_network& net);

}  // namespace insoled::core
