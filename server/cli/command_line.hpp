#pragma once
// The `insoled <command> ...` front end: each command registers itself on the application and
// runs when its subcommand was parsed.

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace insoled::server::cli {

// Exit codes shared by every command.
inline constexpr int exit_ok = 0;
inline constexpr int exit_failure = 1;  // the command ran and failed (bad file, I/O error)
inline constexpr int exit_usage = 2;    // unknown option, missing argument, bad value

// Thrown by a command for a value on its line that turns out to be wrong only when it runs (a
// --start that is not a time, an unknown --tz, a bad --set): one line and exit_usage.
struct usage_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A command: its subcommand is added to `app`; the returned function runs it after parsing and
// returns the process exit code.
using command_runner = std::function<int()>;

struct command {
  CLI::App* app = nullptr;
  command_runner run;
};

// Parses argv and runs the chosen command. Usage errors print one line to stderr and give
// exit_usage; `--help` prints help to stdout and gives exit_ok; an exception escaping a command
// prints "insoled <command>: <what>" and gives exit_failure.
int run_command_line(int argc, char** argv);

}  // namespace insoled::server::cli
