#pragma once
// `insoled hub`: the clinic's server. The same HTTP server, REST API v1 and web/ dashboard as the
// home daemon (server/http), for every wearer in PostgreSQL (hub.database_url), plus POST
// /api/v1/ingest for the homes' uplinks. No state of its own beyond PostgreSQL: several hubs can
// serve one database (docs/scale.md).

#include "config/daemon_config.hpp"

namespace insoled::server::hub {

// Runs on the calling thread until SIGINT or SIGTERM; returns 0. Start-up problems (no
// hub.database_url, PostgreSQL unreachable, a schema newer than this program, a port that cannot
// be bound) throw std::runtime_error with one line. PostgreSQL going away later is survived: the
// requests meanwhile answer 503, and the next ones after it is back are served.
int run_hub(const config::daemon_config& c);

}  // namespace insoled::server::hub
