#pragma once
// `--config FILE` and `--set key=value ...`: how `insoled run` and the commands that work on the
// daemon's database (user, token) are told the configuration.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "config/daemon_config.hpp"

namespace insoled::server::cli {

struct config_flags {
  std::string file;               // empty: the defaults
  std::vector<std::string> sets;  // "key=value", applied after the file
};

// Adds both options to `sub`, writing into `f`. Lifetime: `f` must outlive the parse.
void add_config_flags(CLI::App& sub, config_flags& f);

// The configuration they give. Throws config::config_error (one line).
config::daemon_config load(const config_flags& f);

}  // namespace insoled::server::cli
