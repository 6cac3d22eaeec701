#pragma once
// The wearers' records at the hub: rows only (who may write or read them is server/hub's rule).
// Writes are idempotent upserts keyed as at home (episodes and gaps by (wearer, start), daily
// summaries by (wearer, date)): a retry never duplicates, a correction overwrites. Several rows
// of one kind go in one statement (unnest of arrays), so a batch costs one round trip per kind.
//
// Threading: as the connection (one thread). Errors: pg_error (a foreign-key violation, 23503,
// for a wearer the hub does not know).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/daily/civil_date.hpp"
#include "core/daily/daily_summary.hpp"
#include "core/daily/episode.hpp"
#include "db/postgres/pg_connection.hpp"

namespace insoled::db::pg {

struct wearer_row {
  std::string id;
  std::string name;
  std::string group;  // "healthy" or "patient"
  std::string tz;     // IANA zone
  double height_m = 1.75;
  std::string device;  // the insole's description (free text)
  double created_t_s = 0;
};

// The once-a-second status of a home as it last arrived.
struct status_row {
  std::string wearer_id;
  double received_t_s = 0;           // hub clock
  double sent_t_s = 0;               // home clock
  std::string link;                  // "up", "down", ...
  std::optional<std::string> state;  // the current state's name
  std::optional<double> last_sample_t_s;
  std::string status_json;  // the home's GET /status document
};

// --- wearers ---
// Inserts or updates (name, group, tz, height, device; created_t_s is kept). Throws pg_error
// (23514 check violation: a bad id, group or height).
void put_wearer(connection& c, const wearer_row& w);
std::optional<wearer_row> get_wearer(connection& c, const std::string& id);
std::vector<wearer_row> all_wearers(connection& c);

// --- the record (writes) ---
// Duplicate keys inside one call: the last one wins. Storing a closed episode clears the episode
// in progress with the same start; an episode in progress already stored closed is ignored.
void upsert_episodes(connection& c, const std::string& wearer_id, const std::vector<core::episode>& episodes);
void upsert_gaps(connection& c, const std::string& wearer_id, const std::vector<core::gap>& gaps);
void upsert_summaries(connection& c, const std::string& wearer_id, const std::vector<core::daily_summary>& days);
// The episode in progress; nullopt clears it.
void put_in_progress(connection& c, const std::string& wearer_id, const std::optional<core::episode>& open);
void put_status(connection& c, const status_row& s);

// --- the record (reads) ---
struct episode_range {
  double from_t_s = 0;  // episodes overlapping [from_t_s, to_t_s)
  double to_t_s = 0;
  std::optional<core::state> state;
  std::optional<double> before_start_t_s;  // the cursor
  std::size_t limit = 100;
};
// Newest start first.
std::vector<core::episode> get_episodes(connection& c, const std::string& wearer_id, const episode_range& q);
// By start.
std::vector<core::gap> get_gaps(connection& c, const std::string& wearer_id, double from_t_s, double to_t_s);
// By date.
std::vector<core::daily_summary> get_summaries(connection& c, const std::string& wearer_id, core::civil_date first,
                                               core::civil_date last);
std::optional<core::episode> get_in_progress(connection& c, const std::string& wearer_id);
std::optional<status_row> get_status(connection& c, const std::string& wearer_id);

// Counts of a wearer's rows (tests and the fault test's comparison).
struct record_counts {
  std::int64_t episodes = 0, gaps = 0, summaries = 0;
};
record_counts count_record(connection& c, const std::string& wearer_id);

}  // namespace insoled::db::pg
