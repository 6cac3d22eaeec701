// insoled: a thin entry point; every command lives in server/cli/.
#include "server/cli/command_line.hpp"

int main(int argc, char** argv) { return insoled::server::cli::run_command_line(argc, argv); }
