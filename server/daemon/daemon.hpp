#pragma once
// `insoled run`: the source, the link supervisor, the real-time pipeline and the status board,
// on one io_context, until SIGINT or SIGTERM.

#include "config/daemon_config.hpp"

namespace insoled::server {

// Runs on the calling thread until SIGINT or SIGTERM, then stops the link, flushes the sink and
// returns 0. Start-up problems (model file, storage) throw std::runtime_error with one line.
int run_daemon(const config::daemon_config& c);

}  // namespace insoled::server
