#include "server/daemon/storage_sink.hpp"

#include <stdexcept>

#include "db/connection.hpp"
#include "db/outbox.hpp"
#include "db/sqlite_error.hpp"
#include "db/time_zone_file.hpp"
#include "server/base/log.hpp"

namespace insoled::server {

namespace {

db::writer_options writer_options_of(const config::daemon_config& c) {
  db::writer_options o;
  o.tz = db::load_time_zone(c.wearer.time_zone);
  o.summary_rules = c.summaries;
  o.store.raw_retention_s = c.storage.raw_retention_days * 86400;
  o.open_at_start = true;    // a database that cannot be opened stops the start
  o.shutdown_timeout_s = 2;  // a stop is prompt even while writes fail
  o.log = [](log_level level, const std::string& line) { log_line(level, "storage: " + line); };
  return o;
}

}  // namespace

storage_sink::storage_sink(const config::daemon_config& c, const std::string& classifier, status_board* status) try
    : lock_(c.storage.database),
      writer_(c.storage.database, writer_options_of(c)),
      recorder_(writer_, c.episodes, classifier, c.storage.checkpoint_interval_s),
      status_(status) {
  if (c.storage.raw_samples) raw_.emplace(writer_);
  // The outbox's triggers on or off, in the file the writer has migrated (server/uplink).
  db::connection conn(c.storage.database);
  if (const auto queued = db::set_uplink(conn, !c.uplink.url.empty()); queued > 0)
    log(log_level::info, "uplink: ", queued, " stored records queued for the hub");
} catch (const db::sqlite_error& e) {
  throw std::runtime_error("cannot open or create storage.database: " + std::string(e.what()));
}

void storage_sink::publish(const core::builder_step& step) {
  if (!status_) return;
  if (step.closed) status_->publish_episode({episode_event::kind::ended, *step.closed});
  const auto open = recorder_.in_progress();
  const std::optional<double> start = open ? std::optional(open->start_t_s) : std::nullopt;
  if (open && start != open_start_t_s_) status_->publish_episode({episode_event::kind::started, *open});
  open_start_t_s_ = start;
}

void storage_sink::on_stream_end() {
  publish(recorder_.finish());
  if (raw_) raw_->finish();
}

bool storage_sink::flush() {
  publish(recorder_.finish());
  if (raw_) {
    raw_->finish();
    if (raw_->refused_rows() > 0 || raw_->dropped_samples() > 0)
      log(log_level::warning, "storage: raw samples: ", raw_->refused_rows(), " minutes refused (storage behind), ",
          raw_->dropped_samples(), " samples out of time order dropped");
  }
  writer_.close();
  const auto s = writer_.stats();
  const bool all = s.committed == s.accepted && s.rejected == 0;
  log(all ? log_level::info : log_level::error, "storage: ", s.committed, " of ", s.accepted, " items committed, ",
      s.rejected, " rejected, ", s.failures, " failed attempts, ", s.refused_covered,
      " left out over time already stored");
  return all;
}

}  // namespace insoled::server
