#pragma once
// `insoled run`: the source, the link supervisor, the real-time pipeline and the status board,
// on one io_context, until SIGINT or SIGTERM.

#include "config/daemon_config.hpp"

namespace insoled::server {

// Runs on the calling thread until SIGINT or SIGTERM, then stops the link, flushes the sink and
// returns 0, or 1 when storage lost data at the stop. Start-up problems (model file, a database
// that cannot be opened or created, a time zone) throw std::runtime_error with one line, before
// anything is logged. A replayed recording's header sets the wearer's height and group
// (with_replayed_wearer, server/link/source_factory.hpp).
int run_daemon(const config::daemon_config& configured);

}  // namespace insoled::server
