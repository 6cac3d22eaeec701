// libFuzzer target `tzif` (tests/fuzz/README.md): bytes read as a TZif file (RFC 8536) by the
// project's parser, as the daemon reads /usr/share/zoneinfo/<wearer.time_zone>, then asked what
// the summaries ask of a zone.
//
// Checked: parse_tzif either refuses the bytes or returns a zone that keeps time_zone's contract:
// transitions sorted by time, offsets within RFC 8536's -25 h..+26 h; then for 64 days spread
// over 1970-2100 (chosen from the input's bytes) the local date, the day's first instant and the
// next transition are finite, and a day never starts before the day before it.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/daily/civil_date.hpp"
#include "core/daily/tzif_parser.hpp"
#include "tests/fuzz/fuzz_require.hpp"

using namespace insoled;
using fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto zone = core::parse_tzif("Fuzz/Zone", std::as_bytes(std::span(data, size)), 2100);
  if (!zone) return 0;
  const auto table = zone->transitions();
  for (std::size_t i = 0; i < table.size(); ++i) {
    require(table[i].offset_s >= -89999 && table[i].offset_s <= 93599, "offsets within -25 h..+26 h");
    require(i == 0 || table[i - 1].utc_t_s < table[i].utc_t_s, "transitions sorted by time");
  }
  const long first_day = core::days_from_civil({1970, 1, 1}), last_day = core::days_from_civil({2100, 12, 31});
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a over the input: which days to ask about
  for (std::size_t i = 0; i < size; ++i) h = (h ^ data[i]) * 1099511628211ULL;
  for (int k = 0; k < 64; ++k) {
    h = h * 6364136223846793005ULL + 1442695040888963407ULL;
    const long day = first_day + static_cast<long>((h >> 33) % static_cast<std::uint64_t>(last_day - first_day));
    const core::civil_date d = core::civil_from_days(day);
    const double start = zone->day_start_t_s(d), next = zone->day_start_t_s(core::next_day(d));
    require(std::isfinite(start) && std::isfinite(next), "day starts are finite");
    require(next >= start, "a day never starts before the day before it");
    require(std::isfinite(zone->local_s(start)), "local time is finite");
    (void)zone->local_date(start);
    if (const auto t = zone->next_transition_after(start)) require(*t > start, "the next transition is later");
  }
  return 0;
}
