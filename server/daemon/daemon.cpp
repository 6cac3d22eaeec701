#include "server/daemon/daemon.hpp"

#include <iomanip>
#include <random>
#include <signal.h>
#include <sstream>

#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/strand.hpp>

#include "core/classify/sample_pipeline.hpp"
#include "core/insole/sensor_layout.hpp"
#include "db/connection.hpp"
#include "db/meta.hpp"
#include "db/reader_pool.hpp"
#include "db/schema.hpp"
#include "db/time_zone_file.hpp"
#include "server/auth/auth_service.hpp"
#include "server/base/host_clock.hpp"
#include "server/base/host_clock_watch.hpp"
#include "server/base/log.hpp"
#include "server/daemon/classifier_setup.hpp"
#include "server/daemon/learnt_state_keeper.hpp"
#include "server/daemon/storage_sink.hpp"
#include "server/http/auth_gate.hpp"
#include "server/http/http_server.hpp"
#include "server/link/live_link.hpp"
#include "server/link/source_factory.hpp"
#include "server/link/status_board.hpp"
#include "server/uplink/uplink_sender.hpp"

namespace insoled::server {

namespace {

constexpr double sample_rate_hz = 100;  // PROTOCOL.md section 1

void log_summary(const status_snapshot& s) {
  const auto& f = s.counters.frames;
  log(log_level::info, "stopped after ", static_cast<long long>(s.uptime_s), " s: ", s.samples,
      " samples classified; frames ", f.frames, ", lost samples ", f.lost_samples, ", CRC errors ", f.crc_errors,
      ", bad lines ", f.bad_lines, ", skipped bytes ", f.bytes_skipped, "; link downs ", s.counters.link_downs,
      ", open failures ", s.counters.open_failures, ", gaps ", s.counters.gaps);
}

// wearer.id, or the id kept in the database (made there on first start), or, without a
// database, a random one for this run.
std::string wearer_id_of(const config::daemon_config& c) {
  if (!c.wearer.id.empty()) return c.wearer.id;
  if (!c.storage.database.empty()) {
    try {
      db::connection conn(c.storage.database);
      db::migrate(conn);
      return db::ensure_wearer_id(conn);
    } catch (const std::exception& e) {
      log(log_level::warning, "insoled: cannot keep a wearer id in ", c.storage.database, " (", e.what(),
          "); a random one for this run");
    }
  }
  std::random_device rd;
  std::ostringstream id;
  id << std::hex << std::setfill('0') << std::setw(8) << rd() << std::setw(8) << rd();
  return id.str();
}

// "http://127.0.0.1:8080/" ("http://[::1]:8080/" for an IPv6 address).
std::string dashboard_url(const config::http_config& h, std::uint16_t port) {
  const bool v6 = h.bind.find(':') != std::string::npos;
  return (h.tls_cert.empty() ? "http://" : "https://") + (v6 ? "[" + h.bind + "]" : h.bind) + ":" +
         std::to_string(port) + "/";
}

}  // namespace

int run_daemon(const config::daemon_config& configured) {
  const config::daemon_config c = with_replayed_wearer(configured);
  set_log_level(c.logging.level);
  ::signal(SIGPIPE, SIG_IGN);
  const host_clock_watch clock_watch;  // logs a step of the host's clock; the record keeps its time
  auto chosen = make_configured_classifier(c);
  const std::string method(chosen.classifier->name());

  boost::asio::io_context io(1);
  auto strand = boost::asio::make_strand(io);
  auto source = make_byte_source(strand, c);
  status_board status(host_now_s(), source->description(), method);
  // Before the first log line: a database that cannot be opened is the start-up error's one line.
  std::unique_ptr<storage_sink> storage;
  if (!c.storage.database.empty()) storage = std::make_unique<storage_sink>(c, method, &status);
  auto pipeline = std::make_unique<core::sample_pipeline>(
      core::calibration{}, core::make_sensor_geometry(c.wearer.height_m), sample_rate_hz, chosen.factors,
      std::move(chosen.classifier), chosen.steps, chosen.bridge);
  log(log_level::info, "insoled: source ", source->description(), ", classifier ", method, " (model ",
      chosen.model_path, "), wearer ", c.wearer.height_m, " m ", c.wearer.group,
      c.wearer.height_m != configured.wearer.height_m || c.wearer.group != configured.wearer.group
          ? " (the replayed recording's)"
          : "");
  const std::string wearer_id = c.http.enabled || !c.uplink.url.empty() ? wearer_id_of(c) : std::string();
  if (storage) {
    const auto& r = c.episodes;
    log(log_level::info, "insoled: storing episodes in ", c.storage.database, " (minimum standing ",
        r.min_duration_s[0], " s, walking ", r.min_duration_s[1], " s, off feet ", r.min_duration_s[2],
        " s, merge gap ", r.merge_gap_s, " s, settle ", r.settle_s, " s, walking steps ", r.min_walking_steps,
        ", gap inside ", r.max_gap_inside_s, " s; a day is valid from ", c.summaries.valid_min_coverage_h, " h)");
    if (c.storage.raw_samples)
      log(log_level::info, "insoled: keeping raw samples for ", c.storage.raw_retention_days, " days");
  }
  // The clinicians' logins; on the first start (no user) `admin` gets a random password, shown once.
  auth::auth_service logins(c.storage.database.empty() ? ":memory:" : c.storage.database, c.http.auth);
  http::auth_gate gate(logins);
  sample_sink* sink = storage.get();

  // The one wearer of this home, as the server and the uplink present it (`pool`: the server's
  // read-only connections; the uplink reads none).
  const auto this_wearer = [&](db::reader_pool* pool) {
    return http::wearer_view{.id = wearer_id,
                             .name = c.wearer.name,
                             .group = c.wearer.group,
                             .tz = db::load_time_zone(c.wearer.time_zone),
                             .lag_s = static_cast<double>(pipeline->lag_samples()) / sample_rate_hz,
                             .max_lag_s = static_cast<double>(pipeline->max_lag_samples()) / sample_rate_hz,
                             .status = &status,
                             .store = pool,
                             .height_m = c.wearer.height_m,
                             .storage = storage
                                            ? std::function<db::writer_stats()>([&storage] { return storage->stats(); })
                                            : std::function<db::writer_stats()>()};
  };
  std::unique_ptr<db::reader_pool> readers;
  std::unique_ptr<http::http_server> server;
  if (c.http.enabled) {
    if (!c.storage.database.empty()) readers = std::make_unique<db::reader_pool>(c.storage.database);
    server = std::make_unique<http::http_server>(c.http, http::wearer_list{this_wearer(readers.get())}, &gate,
                                                 INSOLED_VERSION, 1 / sample_rate_hz);
    server->attach({&status});
    server->start();
    log(log_level::info, "insoled: wearer ", server->wearers().front().id, " (", c.wearer.name, "); dashboard at ",
        dashboard_url(c.http, server->port()));
    if (const auto password = logins.ensure_admin(host_now_s()))
      log(log_level::warning, "dashboard: ", dashboard_url(c.http, server->port()), " — log in as admin with password ",
          *password);
  }
  // The uplink to the clinic hub, on its own thread (the outbox fills in the storage's transactions).
  std::unique_ptr<uplink::uplink_sender> uplink;
  if (!c.uplink.url.empty()) {
    uplink = std::make_unique<uplink::uplink_sender>(c.uplink, c.storage.database, &status, this_wearer(nullptr),
                                                     INSOLED_VERSION);
    log(log_level::info, "insoled: uplink to the hub at ", c.uplink.url);
  }
  // What the pipeline learnt about the wearer before a restart; kept while it runs.
  std::unique_ptr<learnt_state_keeper> learnt;
  if (!c.storage.database.empty()) learnt = std::make_unique<learnt_state_keeper>(c, *pipeline, status);
  auto link = make_live_link(strand, std::move(source), link_params_of(c), std::move(pipeline), status, sink);

  boost::asio::signal_set signals(io, SIGINT, SIGTERM);
  signals.async_wait([&link](const boost::system::error_code& ec, int signal_number) {
    if (ec) return;
    log(log_level::info, "insoled: ", signal_number == SIGINT ? "SIGINT" : "SIGTERM", ", stopping");
    link->stop();
  });
  link->start();
  io.run();                    // returns once the link has stopped and its last handler has run
  if (learnt) learnt->save();  // the pipeline lives on in `link` until the end of this scope
  const bool stored = !sink || sink->flush();
  if (uplink) {
    uplink->finish();
    const auto u = uplink->counters();
    log(log_level::info, "uplink: ", u.items_stored, " records stored at the hub, ", u.items_rejected, " refused, ",
        u.posts_failed, " failed posts; ", u.outbox_rows, " waiting in the outbox");
  }
  if (server) server->stop();
  log_summary(status.snapshot(host_now_s()));
  if (!stored) log(log_level::error, "insoled: data was lost at the stop (see the storage line above)");
  return stored ? 0 : 1;
}

}  // namespace insoled::server
