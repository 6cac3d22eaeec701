// `insoled simulate day`: hours at home as one recording, with the ground-truth episodes.
#include <iostream>

#include "server/cli/simulate_command.hpp"

namespace insoled::server::cli {

std::function<int()> add_simulate_day(CLI::App& simulate) {
  auto* app = simulate.add_subcommand("day", "A day at home: off feet, standing spells, walking bouts");
  auto o = std::make_shared<simulate_common>();
  add_simulate_common_options(*app, *o);
  return [] {
    std::cerr << "insoled simulate day: not implemented yet\n";
    return exit_failure;
  };
}

std::function<int()> add_simulate_stream(CLI::App& simulate) {
  auto* app = simulate.add_subcommand("stream", "Stream frames in real time to a file, tty, TCP peer or stdout");
  auto o = std::make_shared<simulate_common>();
  add_simulate_common_options(*app, *o);
  return [] {
    std::cerr << "insoled simulate stream: not implemented yet\n";
    return exit_failure;
  };
}

}  // namespace insoled::server::cli
