#pragma once
// Proleptic Gregorian calendar dates and day numbers (H. Hinnant's days_from_civil algorithms).

#include <optional>
#include <string>
#include <string_view>

namespace insoled::core {

struct civil_date {
  int year = 1970;
  int month = 1;  // 1..12
  int day = 1;    // 1..31

  friend bool operator==(const civil_date&, const civil_date&) = default;
  friend auto operator<=>(const civil_date&, const civil_date&) = default;
};

// Days since 1970-01-01 (negative before).
long days_from_civil(civil_date d);
civil_date civil_from_days(long days);

inline civil_date next_day(civil_date d) { return civil_from_days(days_from_civil(d) + 1); }

// "YYYY-MM-DD".
std::string to_string(civil_date d);
// Parses "YYYY-MM-DD"; nothing for anything else, impossible dates (2026-02-30) included.
std::optional<civil_date> parse_civil_date(std::string_view text);

}  // namespace insoled::core
