#include "server/daemon/daemon.hpp"

#include <signal.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/strand.hpp>

#include "core/classify/sample_pipeline.hpp"
#include "core/insole/sensor_layout.hpp"
#include "server/daemon/classifier_setup.hpp"
#include "server/base/host_clock.hpp"
#include "server/link/live_link.hpp"
#include "server/base/log.hpp"
#include "server/link/source_factory.hpp"
#include "server/link/status_board.hpp"
#include "server/daemon/storage_sink.hpp"

namespace insoled::server {

namespace {

constexpr double sample_rate_hz = 100;  // PROTOCOL.md section 1

void log_summary(const status_snapshot& s) {
  const auto& f = s.counters.frames;
  log(log_level::info, "stopped after ", static_cast<long long>(s.uptime_s), " s: ", s.samples,
      " samples classified; frames ", f.frames, ", lost samples ", f.lost_samples, ", CRC errors ",
      f.crc_errors, ", bad lines ", f.bad_lines, ", skipped bytes ", f.bytes_skipped, "; link downs ",
      s.counters.link_downs, ", open failures ", s.counters.open_failures, ", gaps ", s.counters.gaps);
}

}  // namespace

int run_daemon(const config::daemon_config& c) {
  set_log_level(c.logging.level);
  ::signal(SIGPIPE, SIG_IGN);
  auto chosen = make_configured_classifier(c);
  const std::string method(chosen.classifier->name());

  // Before the first log line: a database that cannot be opened is the start-up error's one line.
  std::unique_ptr<storage_sink> storage;
  if (!c.storage.database.empty()) storage = std::make_unique<storage_sink>(c, method);

  boost::asio::io_context io(1);
  auto strand = boost::asio::make_strand(io);
  auto source = make_byte_source(strand, c);
  status_board status(host_now_s(), source->description(), method);
  auto pipeline = std::make_unique<core::sample_pipeline>(
      core::calibration{}, core::make_sensor_geometry(c.wearer.height_m), sample_rate_hz,
      chosen.factors, std::move(chosen.classifier), chosen.steps, chosen.bridge);
  log(log_level::info, "insoled: source ", source->description(), ", classifier ", method,
      " (model ", chosen.model_path, "), wearer ", c.wearer.height_m, " m ", c.wearer.group);
  if (storage) {
    const auto& r = c.episodes;
    log(log_level::info, "insoled: storing episodes in ", c.storage.database, " (minimum standing ",
        r.min_duration_s[0], " s, walking ", r.min_duration_s[1], " s, off feet ", r.min_duration_s[2],
        " s, merge gap ", r.merge_gap_s, " s, settle ", r.settle_s, " s, walking steps ", r.min_walking_steps,
        ", gap inside ", r.max_gap_inside_s, " s; a day is valid from ", c.summaries.valid_min_coverage_h, " h)");
    if (c.storage.raw_samples)
      log(log_level::info, "insoled: keeping raw samples for ", c.storage.raw_retention_days, " days");
  }
  sample_sink* sink = storage.get();
  auto link = make_live_link(strand, std::move(source), link_params_of(c), std::move(pipeline),
                             status, sink);

  boost::asio::signal_set signals(io, SIGINT, SIGTERM);
  signals.async_wait([&link](const boost::system::error_code& ec, int signal_number) {
    if (ec) return;
    log(log_level::info, "insoled: ", signal_number == SIGINT ? "SIGINT" : "SIGTERM", ", stopping");
    link->stop();
  });
  link->start();
  io.run();  // returns once the link has stopped and its last handler has run
  const bool stored = !sink || sink->flush();
  log_summary(status.snapshot(host_now_s()));
  if (!stored) log(log_level::error, "insoled: data was lost at the stop (see the storage line above)");
  return stored ? 0 : 1;
}

}  // namespace insoled::server
