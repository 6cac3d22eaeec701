#pragma once
// The byte_source the configuration asks for: serial, tcp, replay or the built-in simulator.

#include <memory>

#include <boost/asio/any_io_executor.hpp>

#include "config/daemon_config.hpp"
#include "server/link/byte_source.hpp"
#include "server/link/link_supervisor.hpp"

namespace insoled::server {

// `executor`: the link's strand. Throws std::runtime_error for what cannot start at all.
std::unique_ptr<byte_source> make_byte_source(boost::asio::any_io_executor executor, const config::daemon_config& c);

// The configuration that a replay of a recording runs with: the wearer's height (the sensor
// geometry) and group (the model) from the recording's header where it gives them (PROTOCOL.md
// section 5), as `insoled import` of the same file takes them, so that both store the same record.
// Any other source, or a header that cannot be read here (the replay itself reports it), leaves
// `c` as it is.
config::daemon_config with_replayed_wearer(config::daemon_config c);

// The supervision parameters of `c.source`; the simulator always sends binary frames.
link_params link_params_of(const config::daemon_config& c);

}  // namespace insoled::server
