// `insoled run [--config FILE] [--set key=value ...]`: the daemon.
#include <iostream>
#include <memory>
#include <optional>

#include "config/config_error.hpp"
#include "config/config_loader.hpp"
#include "server/cli/commands.hpp"
#include "server/daemon/daemon.hpp"

namespace insoled::server::cli {

void add_run_command(CLI::App& app, command_registry& out) {
  struct options {
    std::string config_file;
    std::vector<std::string> sets;
  };
  auto o = std::make_shared<options>();
  auto* sub = app.add_subcommand(
      "run", "Run the daemon: read the insoles, classify in real time (default source: simulator)");
  sub->add_option("--config", o->config_file, "Configuration file (see config/insoled.example.json)")
      ->check(CLI::ExistingFile);
  sub->add_option("--set", o->sets, "Override one key, e.g. --set source.kind=serial (repeatable)")
      ->type_name("KEY=VALUE");
  out.push_back({sub, [o]() -> int {
                   config::daemon_config c;
                   try {
                     c = config::load_config(
                         o->config_file.empty() ? std::nullopt : std::optional(o->config_file), o->sets);
                   } catch (const config::config_error& e) {
                     std::cerr << e.what() << "\n";
                     return exit_failure;
                   }
                   return run_daemon(c);
                 }});
}

}  // namespace insoled::server::cli
