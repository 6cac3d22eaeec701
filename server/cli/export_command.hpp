#pragma once
// `insoled summaries` and `insoled episodes` (export_command.cpp).

#include "server/cli/command_line.hpp"

namespace insoled::server::cli {

void add_export_commands(CLI::App& app, std::vector<command>& out);

}  // namespace insoled::server::cli
