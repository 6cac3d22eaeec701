#pragma once
// The built-in simulated day at home as a chunk_feed of binary frames, in real time when paced by
// paced_source: the default source, so the daemon runs with no hardware.

#include <memory>

#include "config/daemon_config.hpp"
#include "server/link/chunk_feed.hpp"

namespace insoled::server {

// The day of a simulated wearer of `c.wearer.group` and height, drawn from `c.source.seed`.
std::unique_ptr<chunk_feed> make_simulator_feed(const config::daemon_config& c);

}  // namespace insoled::server
