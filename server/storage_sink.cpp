#include "server/storage_sink.hpp"

#include "db/time_zone_file.hpp"
#include "server/log.hpp"

namespace insoled::server {

namespace {

db::writer_options writer_options_of(const config::daemon_config& c) {
  db::writer_options o;
  o.tz = db::load_time_zone(c.wearer.time_zone);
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
      recorder_(writer_, core::episode_rules{}, classifier, c.storage.checkpoint_interval_s) {}

void storage_sink::flush() {
  recorder_.finish();
  constexpr double flush_timeout_s = 10;
  if (!writer_.flush(flush_timeout_s))
    log(log_level::error, "storage: not everything could be written within ", flush_timeout_s, " s");
  const auto s = writer_.stats();
  log(log_level::info, "storage: ", s.committed, " of ", s.accepted, " items committed, ", s.rejected,
      " rejected, ", s.failures, " failed attempts");
}

}  // namespace insoled::server
