#include "server/link/live_link.hpp"

namespace insoled::server {

std::shared_ptr<link_supervisor> make_live_link(boost::asio::any_io_executor executor,
                                                std::unique_ptr<byte_source> source, const link_params& params,
                                                std::unique_ptr<core::sample_pipeline> pipeline, status_board& status,
                                                sample_sink* sink) {
  std::shared_ptr<core::sample_pipeline> shared = std::move(pipeline);
  link_handlers handlers;
  const auto deliver = [&status, sink](std::span<const core::pipeline_sample> released) {
    for (const auto& s : released) {
      status.publish(s);
      if (sink) sink->on_sample(s);
    }
  };
  handlers.on_sample = [shared, deliver, sink](const core::raw_frame& f, double t_s, bool link_gap) {
    if (sink) sink->on_frame(f, t_s);
    deliver(shared->push(f, t_s, link_gap));
  };
  handlers.on_link_down = [shared, deliver] { deliver(shared->finish()); };
  handlers.on_finished = [sink] {
    if (sink) sink->on_stream_end();
  };
  handlers.on_gap = [sink](double start_s, double end_s) {
    if (sink) sink->on_gap(start_s, end_s);
  };
  return std::make_shared<link_supervisor>(executor, std::move(source), params, std::move(handlers), status);
}

}  // namespace insoled::server
