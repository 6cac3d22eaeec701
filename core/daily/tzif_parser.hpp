#pragma once
// TZif files (RFC 8536, versions 2-4) to a time_zone, from bytes: no I/O here. The 64-bit block
// gives the explicit transitions; the footer's POSIX TZ rule ("CET-1CEST,M3.5.0,M10.5.0/3")
// extends the table year by year up to `last_year`. Leap-second records are ignored (the host
// clock is POSIX time). Version 1 files (32-bit only) are refused.

#include <cstddef>
#include <optional>
#include <span>
#include <string>

#include "core/daily/time_zone.hpp"

namespace insoled::core {

// Nothing when the bytes are not a well-formed TZif v2+ file.
std::optional<time_zone> parse_tzif(std::string name, std::span<const std::byte> bytes, int last_year = 2100);

// The transitions a POSIX TZ rule gives for the years first_year..last_year, sorted, plus the
// standard offset (its value before the first transition). Nothing when the rule is malformed.
struct posix_tz_table {
  std::int32_t std_offset_s = 0;
  std::vector<zone_transition> transitions;
};
std::optional<posix_tz_table> expand_posix_tz(std::string_view rule, int first_year, int last_year);

}  // namespace insoled::core
