#include "server/simulator_feed.hpp"

#include <stdexcept>

namespace insoled::server {

// Seam for the simulator branch's streaming day generator (core): it plugs in here.
std::unique_ptr<chunk_feed> make_simulator_feed(const config::daemon_config&) {
  throw std::runtime_error("the built-in simulator is not available in this build");
}

}  // namespace insoled::server
