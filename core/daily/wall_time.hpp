#pragma once
// ISO-8601 instants as people type them for `--start`, and local wall-clock time to UTC in a
// time zone. Pure: the zone comes as a table (core/daily/time_zone.hpp).

#include <optional>
#include <string>
#include <string_view>

#include "core/daily/time_zone.hpp"

namespace insoled::core {

// "YYYY-MM-DD", "YYYY-MM-DDTHH:MM", "YYYY-MM-DDTHH:MM:SS[.fff]", each optionally followed by "Z"
// or "+HH:MM" / "-HH:MM" (a space may stand for the "T"). Without an offset the time is local
// wall-clock time in the wearer's zone.
struct wall_time {
  civil_date date;
  double seconds_of_day = 0;        // 0 <= s < 86400 (a leap second is refused)
  std::optional<int> utc_offset_s;  // set when the text gave "Z" or an offset
};

// nullopt when `text` is not one of the forms above or names an impossible date or time.
std::optional<wall_time> parse_wall_time(std::string_view text);

// The instant (seconds since the Unix epoch, UTC) of `w`: its own offset when it has one,
// otherwise the zone's. A local time that a change of offset skips (spring forward) maps as if
// the old offset still held, i.e. to the instant that far after the change; one that happens
// twice (fall back) maps to the first of the two.
double to_utc_s(const wall_time& w, const time_zone& tz);

// The instant (s since the Unix epoch) of an ISO-8601 time that carries Z or an offset, as a
// recording's `# start:` does; nullopt for anything else (a local time without an offset too).
std::optional<double> parse_instant(std::string_view text);

// The instant t_s as "YYYY-MM-DDTHH:MM:SS" local time in `tz` with `decimals` digits of the
// seconds (0..6) and the offset in force ("+01:00"; "Z" instead of "+00:00" when z_for_utc), so
// that a repeated local hour reads unambiguously. parse_wall_time() reads it back.
std::string format_wall_time(double t_s, const time_zone& tz, int decimals = 0, bool z_for_utc = false);

}  // namespace insoled::core
