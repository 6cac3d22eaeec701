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

#include "core/daily/civil_date.hpp"
#include "core/daily/daily_summary.hpp"
#include "core/daily/episode.hpp"
#include "core/daily/time_zone.hpp"
#include "db/connection.hpp"
#include "db/raw_minute_codec.hpp"
#include "db/store_item.hpp"

namespace insoled::db {

struct store_options {
  bool read_only = false;           // a viewer: no migration, no recovery, no writes
  int busy_timeout_ms = 1000;       // how long a write waits for another process's lock
  bool synchronous_full = true;     // fsync at each commit (FULL); NORMAL survives process kills
                                    // but may lose the last commits on power loss
  std::int64_t max_size_bytes = 0;  // 0: unlimited; beyond it writes fail as on a full disk
  // Retention of raw minutes: rows of minutes older than raw_retention_s behind the newest time
  // written (of any item: with raw samples off the old rows still go) are deleted, at most
  // raw_prune_rows per pass, one pass per raw_prune_interval_s of written time, or at the next
  // write while a pass found more than it could delete.
  double raw_retention_s = 7 * 86400.0;
  std::int64_t raw_prune_rows = 60;
  double raw_prune_interval_s = 60;
  // Store the episode a crash left in progress as cut short (recovered()). Only the daemon's own
  // store may: another writer on the same file (insoled import) leaves the in-progress row alone,
  // for it may belong to a daemon that is running now.
  bool recover_in_progress = true;
};

// What write() left out. Time already stored is never stored again: an episode that overlaps a
// stored episode (a second replay or import of the same day, a clock that went back) is refused,
// and so is a gap that overlaps a stored gap; the stored record stays as it was
// (docs/episodes.md, "Storing the same time twice").
struct write_outcome {
  std::size_t refused_episodes = 0;
  std::size_t refused_gaps = 0;
  std::optional<core::episode> first_refused;
};

class statement;

class episode_store {
 public:
  // Opens or creates the file, migrates it and recovers an interrupted episode. Throws
  // sqlite_error or std::runtime_error (schema newer than this program).
  explicit episode_store(const std::string& path, store_options options = {});
  ~episode_store();

  // The episode that the open closed from a crash checkpoint, if any.
  const std::optional<core::episode>& recovered() const { return recovered_; }

  // Writes the items, in order, in one transaction: all or nothing, except what covers time
  // already stored, which is left out and counted (write_outcome).
  write_outcome write(std::span<const store_item> items);
  // Whether a stored episode overlaps [t0_s, t1_s) by more than a microsecond. REQUIRES: writable.
  bool covered(double t0_s, double t1_s);

  // Episodes overlapping [t0_s, t1_s), plus the one before t0_s if any, sorted by start.
  std::vector<core::episode> episodes_between(double t0_s, double t1_s);
  // Gaps overlapping [t0_s, t1_s) (and the one starting last before t0_s), sorted by start.
  std::vector<core::gap> gaps_between(double t0_s, double t1_s);
  std::optional<core::episode> in_progress();
  // Rows of minutes in [t0_s, t1_s), by minute and first sample.
  std::vector<raw_minute> raw_minutes_between(std::int64_t t0_s, std::int64_t t1_s);
  // The raw samples with t0_s <= t_s < t1_s, decoded, in time order. Throws std::runtime_error
  // naming the row when a stored row is not well formed.
  std::vector<raw_sample> raw_samples_between(double t0_s, double t1_s);

  // Recomputes the summaries of local days first..last from the stored episodes and gaps, stores
  // them (replacing older ones) and returns them.
  std::vector<core::daily_summary> recompute_summaries(const core::time_zone& tz, core::civil_date first,
                                                       core::civil_date last, const core::summary_rules& rules = {});
  // Stored summaries of days first..last, by date.
  std::vector<core::daily_summary> summaries_between(core::civil_date first, core::civil_date last);

  connection& db() { return db_; }

 private:
  struct statements;
  void recover();
  bool covered(statement& overlap, double t0_s, double t1_s);
  // One bounded pass of raw retention; returns the rows deleted. Inside write()'s transaction.
  std::int64_t prune_raw_minutes(double newest_t_s);

  store_options options_;
  connection db_;
  std::unique_ptr<statements> st_;
  std::optional<core::episode> recovered_;
  double next_prune_t_s_ = -1e300;  // written time at which the next retention pass runs
};

}  // namespace insoled::db
