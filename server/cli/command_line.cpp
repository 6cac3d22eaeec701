#include "server/cli/command_line.hpp"

#include <exception>
#include <iostream>

#include "server/cli/commands.hpp"
#include "server/cli/export_command.hpp"

namespace insoled::server::cli {

namespace {

void register_all(CLI::App& app, command_registry& out) {
  add_run_command(app, out);
  add_decode_command(app, out);
  add_factors_command(app, out);
  add_train_command(app, out);
  add_evaluate_command(app, out);
  add_classify_command(app, out);
  add_importance_command(app, out);
  add_apen_command(app, out);
  add_simulate_command(app, out);
  add_summarize_command(app, out);
  add_export_commands(app, out);
  add_user_command(app, out);
  add_token_command(app, out);
  add_hub_command(app, out);
  add_import_command(app, out);
}

// "user add" for `insoled user add`: the command's names below the application.
std::string command_path(const CLI::App* a) {
  std::string path = a->get_name();
  for (const CLI::App* p = a->get_parent(); p && p->get_parent(); p = p->get_parent())
    path = p->get_name() + " " + path;
  return path;
}

}  // namespace

int run_command_line(int argc, char** argv) {
  CLI::App app{"insoled: standing and walking from force-sensing insoles", "insoled"};
  app.require_subcommand(1);
  command_registry commands;
  register_all(app, commands);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    // Help of the innermost command named on the line (`insoled factors --help`).
    const CLI::App* shown = &app;
    while (!shown->get_subcommands().empty()) shown = shown->get_subcommands().front();
    std::cout << shown->help();
    return exit_ok;
  } catch (const CLI::ParseError& e) {
    // One clear line; CLI11 names the option or argument at fault.
    if (app.get_subcommands().empty() && argc > 1 && argv[1][0] != '-') {
      std::string names;
      for (const auto& c : commands) names += (names.empty() ? "" : ", ") + c.app->get_name();
      std::cerr << "insoled: unknown command \"" << argv[1] << "\" (commands: " << names << "; see insoled --help)\n";
      return exit_usage;
    }
    std::string where = "insoled";
    for (const CLI::App* a = &app; !a->get_subcommands().empty();) {
      a = a->get_subcommands().front();
      where += " " + a->get_name();
    }
    std::cerr << where << ": " << e.what() << " (see " << where << " --help)\n";
    return exit_usage;
  }

  for (auto& c : commands) {
    if (!c.app->parsed()) continue;
    try {
      return c.run();
    } catch (const usage_error& e) {
      const std::string where = "insoled " + c.app->get_name();
      std::cerr << where << ": " << e.what() << " (see " << where << " --help)\n";
      return exit_usage;
    } catch (const std::exception& e) {
      std::cerr << "insoled " << command_path(c.app) << ": " << e.what() << "\n";
      return exit_failure;
    }
  }
  return exit_usage;
}

}  // namespace insoled::server::cli
