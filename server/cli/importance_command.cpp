// `insoled importance --model MODEL.json`: Garson's relative importance of the ANN inputs
// (eq. 16, the paper's Fig. 10).
#include <cstdio>
#include <iostream>

#include "config/model_file.hpp"
#include "core/classify/garson.hpp"
#include "server/cli/commands.hpp"

namespace insoled::server::cli {

namespace {

int run_importance(const std::string& path) {
  const auto m = config::load_model(path);
  const auto ri = core::garson_importance(m.ann);
  std::cout << "Garson's relative importance (eq. 16), model " << path << " (group " << m.group << ")\n";
  char line[128];
  for (std::size_t i = 0; i < ri.size(); ++i) {
    std::snprintf(line, sizeof line, "%-13s %6.2f %%  %s\n", std::string(core::ann_input_names[i]).c_str(), 100 * ri[i],
                  std::string(static_cast<std::size_t>(ri[i] * 200 + 0.5), '#').c_str());
    std::cout << line;
  }
  return exit_ok;
}

}  // namespace

void add_importance_command(CLI::App& app, command_registry& out) {
  auto path = std::make_shared<std::string>();
  auto* sub = app.add_subcommand("importance", "Garson's relative importance of the ANN inputs (eq. 16)");
  sub->add_option("--model", *path, "Model file (JSON)")->required();
  out.push_back({sub, [path] { return run_importance(*path); }});
}

}  // namespace insoled::server::cli
