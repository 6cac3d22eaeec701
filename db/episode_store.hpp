#pragma once
// The episode and summary store over one SQLite file (schema.hpp): WAL mode, migrations on open,
// and crash recovery: an in-progress checkpoint left by a killed process is closed, cut short,
// when the store opens.
//
// Threading: one thread at a time (episode_writer owns one on its thread; readers open their own,
// WAL lets them read while the writer writes). Errors: sqlite_error, nothing half-written (every
// write is one transaction).

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/civil_date.hpp"
#include "core/daily_summary.hpp"
#include "core/episode.hpp"
#include "core/time_zone.hpp"
#include "db/connection.hpp"
#include "db/store_item.hpp"

namespace insoled::db {

struct store_options {
  bool read_only = false;            // a viewer: no migration, no recovery, no writes
  int busy_timeout_ms = 1000;        // how long a write waits for another process's lock
  bool synchronous_full = true;      // fsync at each commit (FULL); NORMAL survives process kills
                                     // but may lose the last commits on power loss
  std::int64_t max_size_bytes = 0;   // 0: unlimited; beyond it writes fail as on a full disk
  double raw_retention_s = 7 * 86400.0;  // raw minutes older than this behind the newest go
};

class episode_store {
 public:
  // Opens or creates the file, migrates it and recovers an interrupted episode. Throws
  // sqlite_error or std::runtime_error (schema newer than this program).
  explicit episode_store(const std::string& path, store_options options = {});
  ~episode_store();

  // The episode that the open closed from a crash checkpoint, if any.
  const std::optional<core::episode>& recovered() const { return recovered_; }

  // Writes the items, in order, in one transaction: all or nothing.
  void write(std::span<const store_item> items);

  // Episodes overlapping [t0_s, t1_s), plus the one before t0_s if any, sorted by start.
  std::vector<core::episode> episodes_between(double t0_s, double t1_s);
  // Gaps overlapping [t0_s, t1_s) (and the one starting last before t0_s), sorted by start.
  std::vector<core::gap> gaps_between(double t0_s, double t1_s);
  std::optional<core::episode> in_progress();
  std::vector<raw_minute> raw_minutes_between(std::int64_t t0_s, std::int64_t t1_s);

  // Recomputes the summaries of local days first..last from the stored episodes and gaps, stores
  // them (replacing older ones) and returns them.
  std::vector<core::daily_summary> recompute_summaries(const core::time_zone& tz, core::civil_date first,
                                                       core::civil_date last,
                                                       const core::summary_rules& rules = {});
  // Stored summaries of days first..last, by date.
  std::vector<core::daily_summary> summaries_between(core::civil_date first, core::civil_date last);

  connection& db() { return db_; }

 private:
  struct statements;
  void recover();

  store_options options_;
  connection db_;
  std::unique_ptr<statements> st_;
  std::optional<core::episode> recovered_;
};

}  // namespace insoled::db
