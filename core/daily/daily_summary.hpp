#pragma once
// The daily summary of activity (docs/episodes.md). Field names are the contract: JSON keys, CSV columns,
// database columns and REST fields use exactly these.

#include <array>
#include <string>

namespace insoled::core {

struct summary_rules {
  double valid_min_coverage_h = 10;  // a day is valid with at least this many hours of data
};

// One local calendar day of the wearer's time zone. Durations in seconds; episodes crossing a
// midnight are split at it (steps in proportion to covered time); bouts are counted whole, on the
// day they start. Details and the DST hour mapping: docs/episodes.md.
struct daily_summary {
  std::string date;       // local date, "YYYY-MM-DD"
  std::string tz;         // IANA zone name the day was cut in
  double coverage_s = 0;  // seconds with samples (= walking_s + standing_s + off_feet_s)
  bool valid = false;     // coverage_s >= valid_min_coverage_h
  double walking_s = 0;
  double standing_s = 0;
  double off_feet_s = 0;
  long walking_bouts = 0;    // walking episodes starting this day
  long bouts_lt10s = 0;      // of them: shorter than 10 s
  long bouts_10_30s = 0;     // 10 s <= d < 30 s
  long bouts_30_60s = 0;     // 30 s <= d < 60 s
  long bouts_ge60s = 0;      // 60 s and longer
  double bout_median_s = 0;  // of walking bout durations (linear interpolation); 0 without bouts
  double bout_p90_s = 0;
  double bout_longest_s = 0;
  long steps = 0;                                // heel strikes in walking episodes
  double cadence_spm = 0;                        // steps / walking minutes; 0 without walking
  long sit_to_stand = 0;                         // off-feet episodes followed directly by standing or walking
  std::array<double, 24> walking_min_by_hour{};  // walking minutes per local wall-clock hour
};

}  // namespace insoled::core
