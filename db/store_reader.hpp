#pragma once
// Read-side queries of the server over its own read-only connection (WAL lets it read while the
// storage thread writes): the daily summaries, a page of episodes newest first, the episode in
// progress, the gaps.
//
// Threading: one thread at a time (reader_pool hands each to one request). Errors: sqlite_error
// (file missing, unreadable, or older than schema version 3).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/daily/civil_date.hpp"
#include "core/daily/daily_summary.hpp"
#include "core/daily/episode.hpp"
#include "db/connection.hpp"
#include "db/summary_table.hpp"

namespace insoled::db {

struct episode_page_query {
  double from_t_s = 0;  // episodes overlapping [from_t_s, to_t_s)
  double to_t_s = 0;
  std::optional<core::state> state;        // only this state
  std::optional<double> before_start_t_s;  // the cursor: only episodes starting before this
  std::size_t limit = 100;                 // at most this many
};

class store_reader {
 public:
  // Opens `path` read-only. Throws sqlite_error when it cannot be opened or is not an insoled
  // database (schema version < 3).
  explicit store_reader(const std::string& path);
  // Neither copied nor moved: the kept summaries' query refers to this reader's connection.
  store_reader(const store_reader&) = delete;
  store_reader& operator=(const store_reader&) = delete;

  // Stored summaries of days first..last, by date.
  std::vector<core::daily_summary> summaries(core::civil_date first, core::civil_date last);
  // Closed episodes matching q, newest start first.
  std::vector<core::episode> episodes(const episode_page_query& q);
  // The checkpoint of the open episode (cut_short false), if any.
  std::optional<core::episode> in_progress();
  // Gaps overlapping [from_t_s, to_t_s), by start.
  std::vector<core::gap> gaps(double from_t_s, double to_t_s);
  // The wearer id kept in the file (db/meta.hpp), if any (none before schema version 4).
  std::optional<std::string> wearer_id();
  // The newest time anything was stored (an episode's or a gap's end), if any.
  std::optional<double> last_stored_t_s();

 private:
  connection db_;
  std::optional<summary_query> summaries_;  // prepared at the first summaries(), kept (after db_: goes first)
};

}  // namespace insoled::db
