#include "server/classifier_setup.hpp"

#include <stdexcept>

namespace insoled::server {

// Seam for the classifiers branch (config::load_model + core::make_classifier).
configured_classifier make_configured_classifier(const config::daemon_config&) {
  throw std::runtime_error("no classifier models in this build");
}

}  // namespace insoled::server
