#pragma once
// The few lines that describe a model's parameters, printed by train and evaluate.

#include <ostream>

#include "core/classify/model.hpp"

namespace insoled::server::cli {

void print_model_summary(std::ostream& out, const core::model& m);

}  // namespace insoled::server::cli
