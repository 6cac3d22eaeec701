#include "server/cli/config_flags.hpp"

#include <optional>

#include "config/config_loader.hpp"

namespace insoled::server::cli {

void add_config_flags(CLI::App& sub, config_flags& f) {
  sub.add_option("--config", f.file, "Configuration file (see config/insoled.example.json)")->check(CLI::ExistingFile);
  sub.add_option("--set", f.sets,
                 "Override one key, e.g. --set storage.database=/var/lib/insoled/insoled.db (repeatable)")
      ->type_name("KEY=VALUE");
}

config::daemon_config load(const config_flags& f) {
  return config::load_config(f.file.empty() ? std::nullopt : std::optional(f.file), f.sets);
}

}  // namespace insoled::server::cli
