#include "server/base/log.hpp"

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <string>
#include <unistd.h>

namespace insoled::server {

namespace {

std::atomic<int> min_level{static_cast<int>(log_level::info)};

struct style {
  bool terminal = ::isatty(STDERR_FILENO) == 1;
  bool journal = std::getenv("JOURNAL_STREAM") != nullptr;
};

const style& output_style() {
  static const style s;
  return s;
}

// Name, syslog priority prefix (sd-daemon(3)) and terminal colour of each level, by its value.
struct level_style {
  std::string_view name, syslog_prefix, colour;
};
constexpr level_style level_styles[] = {
    {"debug", "<7>", "\033[2m"},
    {"info", "<6>", ""},
    {"warning", "<4>", "\033[33m"},
    {"error", "<3>", "\033[31m"},
};

const level_style& style_of(log_level l) { return level_styles[static_cast<int>(l)]; }

}  // namespace

void set_log_level(log_level level) { min_level = static_cast<int>(level); }

bool log_enabled(log_level level) { return static_cast<int>(level) >= min_level.load(); }

void log_line(log_level level, std::string_view message) {
  if (!log_enabled(level)) return;
  const auto& s = output_style();
  std::string line;
  if (s.journal && !s.terminal) {
    line += style_of(level).syslog_prefix;
  } else {
    // A terminal or a plain file: a UTC time stamp, as journald would add one.
    const auto now = std::chrono::system_clock::now();
    const std::time_t t = std::chrono::system_clock::to_time_t(now);
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()) % 1000;
    std::tm tm{};
    ::gmtime_r(&t, &tm);
    char stamp[40];
    const auto n = std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%S", &tm);
    line.append(stamp, n);
    char frac[8];
    std::snprintf(frac, sizeof frac, ".%03dZ ", static_cast<int>(ms.count()));
    line += frac;
  }
  const auto& ls = style_of(level);
  if (s.terminal) line += ls.colour;
  line += ls.name;
  line += ": ";
  line += message;
  if (s.terminal && !ls.colour.empty()) line += "\033[0m";
  line += '\n';
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t w = ::write(STDERR_FILENO, line.data() + done, line.size() - done);
    if (w <= 0) break;
    done += static_cast<std::size_t>(w);
  }
}

}  // namespace insoled::server
