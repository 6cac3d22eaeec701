#include "server/storage_sink.hpp"

#include "db/time_zone_file.hpp"
#include "server/log.hpp"

namespace insoled::server {

namespace {

db::writer_options writer_options_of(const config::daemon_config& c) {
  db::writer_options o;
  o.tz = db::load_time_zone(c.wearer.time_zone);
  o.summary_rules = c.summaries;
  o.store.raw_retention_s = c.storage.raw_retention_days * 86400;
  o.log = [](db::log_level level, const std::string& line) {
    log_line(level == db::log_level::info      ? log_level::info
             : level == db::log_level::warning ? log_level::warning
                                               : log_level::error,
             "storage: " + line);
  };
  return o;
}

}  // namespace

storage_sink::storage_sink(const config::daemon_config& c, const std::string& classifier)
    : writer_(c.storage.database, writer_options_of(c)),
      recorder_(writer_, c.episodes, classifier, c.storage.checkpoint_interval_s) {
  if (c.storage.raw_samples) raw_.emplace(writer_);
}

void storage_sink::on_stream_end() {
  recorder_.finish();
  if (raw_) raw_->finish();
}

void storage_sink::flush() {
  recorder_.finish();
  if (raw_) {
    raw_->finish();
    if (raw_->refused_rows() > 0 || raw_->dropped_samples() > 0)
      log(log_level::warning, "storage: raw samples: ", raw_->refused_rows(), " minutes refused (storage behind), ",
          raw_->dropped_samples(), " samples out of time order dropped");
  }
  constexpr double flush_timeout_s = 10;
  if (!writer_.flush(flush_timeout_s))
    log(log_level::error, "storage: not everything could be written within ", flush_timeout_s, " s");
  const auto s = writer_.stats();
  log(log_level::info, "storage: ", s.committed, " of ", s.accepted, " items committed, ", s.rejected,
      " rejected, ", s.failures, " failed attempts, ", s.refused_covered, " left out over time already stored");
}

}  // namespace insoled::server
