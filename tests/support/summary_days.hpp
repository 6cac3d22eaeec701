#pragma once
// Thirty days of daily summaries ending today (UTC), the same for the server's tests
// (tests/server/http) and its load benchmark (bench/server/http_bench_server): every field set,
// so that the JSON, CSV and FHIR exports have something in each column. Day i (0 the oldest):
// steps 5000 + 10 i, walking_s 3600 + 60 i, coverage_s 40000 + i, walking bouts 20 + i, walking
// minutes in the hours 7-21 (hour 8: 30 + i / 2).
//
// Header-only: the benchmarks link no test support library.

#include <string>
#include <vector>

#include "core/daily/daily_summary.hpp"
#include "core/daily/time_zone.hpp"
#include "db/summary_table.hpp"
#include "db/transaction.hpp"

namespace insoled::test {

inline std::vector<core::daily_summary> thirty_summary_days(double now_s) {
  std::vector<core::daily_summary> days;
  const auto today = core::time_zone::utc().local_date(now_s);
  for (int i = 0; i < 30; ++i) {
    core::daily_summary d;
    d.date = core::to_string(core::civil_from_days(core::days_from_civil(today) - 29 + i));
    d.tz = "UTC";
    d.coverage_s = 40000 + i;
    d.valid = true;
    d.walking_s = 3600 + 60.0 * i;
    d.standing_s = 7200;
    d.off_feet_s = d.coverage_s - d.walking_s - d.standing_s;
    d.walking_bouts = 20 + i;
    d.bouts_lt10s = 5;
    d.bouts_10_30s = 8;
    d.bouts_30_60s = 4;
    d.bouts_ge60s = 3 + i;
    d.bout_median_s = 21.5;
    d.bout_p90_s = 75.25;
    d.bout_longest_s = 600.5;
    d.steps = 5000 + 10 * i;
    d.cadence_spm = 98.75;
    d.sit_to_stand = 12;
    for (int h = 7; h < 22; ++h) d.walking_min_by_hour[static_cast<std::size_t>(h)] = 3.5 + h * 0.25;
    d.walking_min_by_hour[8] = 30 + i * 0.5;
    days.push_back(d);
  }
  return days;
}

// Stores them in `db` (an open store's connection), in one transaction.
inline void store_thirty_summary_days(db::connection& db, double now_s) {
  db::transaction tx(db);
  db::put_summaries(db, thirty_summary_days(now_s));
  tx.commit();
}

}  // namespace insoled::test
