#pragma once
// The daemon's log: one line per message to stderr, with its level. No colour codes unless stderr
// is a terminal; when stderr is the journal (systemd sets JOURNAL_STREAM) each line starts with
// its syslog priority (<3> .. <7>) so journalctl shows the right level. Thread-safe.

#include <sstream>
#include <string_view>

#include "config/daemon_config.hpp"

namespace insoled::server {

using config::log_level;

// Messages below `level` are dropped. Call before other threads log.
void set_log_level(log_level level);
bool log_enabled(log_level level);

// Writes one line (a newline is added) with a single write(2).
void log_line(log_level level, std::string_view message);

// log(log_level::info, "link up: ", source, " after ", n, " s"): the arguments streamed in order.
template <class... T>
void log(log_level level, const T&... parts) {
  if (!log_enabled(level)) return;
  std::ostringstream s;
  (s << ... << parts);
  log_line(level, s.str());
}

}  // namespace insoled::server
