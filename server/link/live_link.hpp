#pragma once
// The real-time path, wired: link supervisor -> sample pipeline -> status board -> sink. Each
// sample is classified and published on the strand as soon as its frame is parsed.

#include <memory>

#include <boost/asio/any_io_executor.hpp>

#include "core/classify/sample_pipeline.hpp"
#include "server/link/byte_source.hpp"
#include "server/link/link_supervisor.hpp"
#include "server/link/sample_sink.hpp"
#include "server/link/status_board.hpp"

namespace insoled::server {

// `executor` must be a strand; `source` made on it. `status` and `sink` (may be null) must outlive
// the returned supervisor's last handler (i.e. until the io_context has stopped running).
std::shared_ptr<link_supervisor> make_live_link(boost::asio::any_io_executor executor,
                                                std::unique_ptr<byte_source> source, const link_params& params,
                                                std::unique_ptr<core::sample_pipeline> pipeline, status_board& status,
                                                sample_sink* sink);

}  // namespace insoled::server
