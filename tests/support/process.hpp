#pragma once
// Runs a child process for a test: feeds stdin, collects stdout and stderr, and kills it when it
// outlives its time bound, so that no test can leave a process behind or hang CI.

#include <chrono>
#include <string>
#include <vector>

namespace insoled::test {

struct process_result {
  int exit_code = -1;      // exit status, or 128 + signal when killed by one
  bool timed_out = false;  // true when the bound ran out and the child was killed
  std::string out;
  std::string err;
};

// In a forked child: replaces the process with argv (argv[0] is the program path), or exits 127.
[[noreturn]] void exec_or_exit(const std::vector<std::string>& argv);

// argv[0] is the program path. The child is killed (SIGKILL) after `timeout`.
process_result run_process(const std::vector<std::string>& argv, const std::string& stdin_data = {},
                           std::chrono::milliseconds timeout = std::chrono::seconds(120));

// The last line of a program's output without its newline ("" for none): where the CLI prints a
// token or a password for scripts.
std::string last_line(const std::string& text);

// The built `insoled` executable followed by `args`.
process_result run_insoled(const std::vector<std::string>& args, const std::string& stdin_data = {},
                           std::chrono::milliseconds timeout = std::chrono::seconds(120));

}  // namespace insoled::test
