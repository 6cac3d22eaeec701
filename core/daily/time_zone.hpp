#pragma once
// A time zone as a precomputed table of UTC offset changes: no files, no clock. Build it from a
// TZif file's bytes (tzif_parser.hpp; db/time_zone_file.hpp reads the file) or by hand in tests.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/daily/civil_date.hpp"

namespace insoled::core {

// From utc_t_s on (seconds since the Unix epoch), local time = UTC + offset_s.
struct zone_transition {
  std::int64_t utc_t_s = 0;
  std::int32_t offset_s = 0;
};

class time_zone {
 public:
  // REQUIRES: transitions sorted by utc_t_s. `initial_offset_s` holds before the first one.
  time_zone(std::string name, std::int32_t initial_offset_s, std::vector<zone_transition> transitions);
  static time_zone utc() { return {"UTC", 0, {}}; }

  const std::string& name() const { return name_; }
  std::span<const zone_transition> transitions() const { return transitions_; }

  // Offset of local time from UTC at the instant t_s, seconds.
  std::int32_t utc_offset_s(double t_s) const;
  // Local wall-clock seconds since 1970-01-01T00:00 local, for the instant t_s.
  double local_s(double t_s) const { return t_s + utc_offset_s(t_s); }
  civil_date local_date(double t_s) const;
  // The first instant of the local calendar day d (UTC seconds): local midnight, or, where a
  // change of offset skips midnight, the first instant after it.
  double day_start_t_s(civil_date d) const;
  // The first offset change strictly after t_s, if any.
  std::optional<double> next_transition_after(double t_s) const;

 private:
  std::string name_;
  std::int32_t initial_offset_s_;
  std::vector<zone_transition> transitions_;
};

}  // namespace insoled::core
