#include "server/daemon/classifier_setup.hpp"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>
#include <vector>

#include "config/model_file.hpp"
#include "core/classify/make_classifier.hpp"

namespace insoled::server {

namespace {

namespace fs = std::filesystem;

// Where default models are looked for, in order: $INSOLED_MODELS_DIR, the source tree's models/
// (a build tree's server/insoled), an installation's share/insoled/models.
std::vector<fs::path> model_dirs() {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("INSOLED_MODELS_DIR")) dirs.emplace_back(env);
  std::error_code ec;
  const auto exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    dirs.push_back(exe.parent_path().parent_path().parent_path() / "models");
    dirs.push_back(exe.parent_path().parent_path() / "share" / "insoled" / "models");
  }
  dirs.emplace_back("/usr/share/insoled/models");
  return dirs;
}

std::string default_model_path(const std::string& group) {
  std::string looked;
  for (const auto& dir : model_dirs()) {
    const auto p = dir / (group + ".json");
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return p.string();
    looked += (looked.empty() ? "" : ", ") + p.string();
  }
  throw std::runtime_error("classifier: no default model for group " + group + " (looked for " + looked +
                           "); set classifier.model");
}

}  // namespace

configured_classifier make_configured_classifier(const config::daemon_config& c) {
  configured_classifier out;
  out.model_path = c.classifier.model.empty() ? default_model_path(c.wearer.group) : c.classifier.model;
  const core::model m = config::load_model(out.model_path);  // throws one line naming the file
  if (c.classifier.method == core::classifier_method::ann && !m.ann.well_formed())
    throw std::runtime_error("classifier: " + out.model_path +
                             " has no trained ANN; set "
                             "classifier.method to tam or cop_w");
  out.classifier = core::make_classifier(m, c.classifier.method);
  out.factors = core::factors_of(m, c.classifier.method);
  out.steps = m.tam;
  out.bridge = core::bridge_of(core::filter_of(m, c.classifier.method));
  return out;
}

}  // namespace insoled::server
