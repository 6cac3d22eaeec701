#pragma once
// The built-in simulated day at home as a chunk_feed of binary frames, in real time when paced by
// paced_source: the default source, so the daemon runs with no hardware.

#include <memory>

#include "config/daemon_config.hpp"
#include "server/chunk_feed.hpp"

namespace insoled::server {

// The day for `c.wearer` from `c.source.seed`. Throws std::runtime_error when unavailable.
std::unique_ptr<chunk_feed> make_simulator_feed(const config::daemon_config& c);

}  // namespace insoled::server
