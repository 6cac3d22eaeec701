#pragma once
// Every subcommand of `insoled`, one registration function each (defined in <name>_command.cpp).

#include "server/cli/command_line.hpp"

namespace insoled::server::cli {

using command_registry = std::vector<command>;

// Each adds one subcommand to `app` and its runner to `out`; add_X_command is in X_command.cpp.
void add_decode_command(CLI::App& app, command_registry& out);
void add_factors_command(CLI::App& app, command_registry& out);
void add_train_command(CLI::App& app, command_registry& out);
void add_evaluate_command(CLI::App& app, command_registry& out);
void add_classify_command(CLI::App& app, command_registry& out);
void add_importance_command(CLI::App& app, command_registry& out);
void add_apen_command(CLI::App& app, command_registry& out);
void add_simulate_command(CLI::App& app, command_registry& out);
void add_summarize_command(CLI::App& app, command_registry& out);
void add_import_command(CLI::App& app, command_registry& out);  // import_command.cpp
void add_run_command(CLI::App& app, command_registry& out);
void add_user_command(CLI::App& app, command_registry& out);
void add_token_command(CLI::App& app, command_registry& out);
void add_hub_command(CLI::App& app, command_registry& out);  // hub_command.cpp

}  // namespace insoled::server::cli
