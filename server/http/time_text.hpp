#pragma once
// Instants as the API reads and writes them: ISO-8601 with an offset ("2026-12-16T08:30:00Z",
// "2026-12-16T09:30:00.250+01:00") or a calendar date in the wearer's zone ("2026-12-16", its
// local midnight). Pure.

#include <optional>
#include <string>
#include <string_view>

#include "core/time_zone.hpp"

namespace insoled::server::http {

// Seconds since the Unix epoch; nothing for text in neither form or an impossible date/time.
// A date is the first instant of that local day, or of the day after when `end_of_day` (so that
// to=2026-12-16 includes the whole day).
std::optional<double> parse_instant(std::string_view text, const core::time_zone& tz, bool end_of_day = false);

// "2026-12-16T09:30:00.250+01:00": the instant in local time of `tz`, milliseconds, with its offset.
std::string iso_local(double t_s, const core::time_zone& tz);

}  // namespace insoled::server::http
