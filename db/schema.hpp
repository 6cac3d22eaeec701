#pragma once
// The database schema, versioned with PRAGMA user_version. Migration N takes a file from version
// N-1 to N inside one transaction; the list is append-only (never edit a released step).
//
//   1: episodes, gaps, in_progress (the checkpoint of the open episode)
//   2: daily_summaries, raw_minutes
//   3: raw_minutes keyed by (minute_t_s, first_t_s), data as db/raw_minute_codec.hpp
//   4: meta (key/value facts about the file: the wearer's id, db/meta.hpp)
//   5: users, api_tokens, sessions, access_log (the clinicians' logins, server/auth/)
//   6: outbox and its triggers on episodes, gaps, daily_summaries (the uplink, db/outbox.hpp)
//   7: learnt_state (what the pipeline learnt about the wearer and insole, db/learnt_state_store.hpp)
//   8: episodes.faulty_sensors, in_progress.faulty_sensors (data quality), learnt_state.sensor_faults

namespace insoled::db {

class connection;

inline constexpr int schema_version = 8;

// Brings the file to `target` (default: the latest), each step in its own transaction, which
// reads the version again under the write lock (so connections that migrate the same file at
// once, such as the daemon's storage and its logins, each run a step at most once). Throws
// sqlite_error on failure (the file stays at the last completed version) and std::runtime_error
// for a file newer than this program.
void migrate(connection& db, int target = schema_version);

}  // namespace insoled::db
