// `insoled run [--config FILE] [--set key=value ...]`: the daemon.
#include <iostream>
#include <memory>

#include "config/config_error.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/config_flags.hpp"
#include "server/daemon/daemon.hpp"

namespace insoled::server::cli {

void add_run_command(CLI::App& app, command_registry& out) {
  auto o = std::make_shared<config_flags>();
  auto* sub =
      app.add_subcommand("run", "Run the daemon: read the insoles, classify in real time (default source: simulator)");
  add_config_flags(*sub, *o);
  out.push_back({sub, [o]() -> int {
                   config::daemon_config c;
                   try {
                     c = load(*o);
                   } catch (const config::config_error& e) {
                     std::cerr << e.what() << "\n";
                     return exit_failure;
                   }
                   return run_daemon(c);
                 }});
}

}  // namespace insoled::server::cli
