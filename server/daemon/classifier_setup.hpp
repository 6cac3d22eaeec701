#pragma once
// The classifier and factor parameters the configuration asks for: the model file (or the
// default model of the wearer's group) and the method.

#include <cstddef>
#include <memory>
#include <string>

#include "config/daemon_config.hpp"
#include "core/classify/classifier.hpp"
#include "core/classify/run_bridge.hpp"
#include "core/classify/tam.hpp"
#include "core/signal/factors.hpp"

namespace insoled::server {

struct configured_classifier {
  std::unique_ptr<core::classifier> classifier;
  core::factor_params factors;  // the model's factor parameters
  core::tam_params steps;       // the model's GRF_TH per foot, for step detection
  core::run_bridge bridge;      // the method's post-filter bridge (core/classify/run_bridge.hpp)
  std::string model_path;       // where the model came from, for the log
};

// Throws std::runtime_error (one line naming the file) when the model cannot be loaded.
configured_classifier make_configured_classifier(const config::daemon_config& c);

}  // namespace insoled::server
