#pragma once
// The hub's PostgreSQL schema, versioned in the table schema_migrations (one row per applied
// step). Migration N runs in one transaction under a transaction-scoped advisory lock, so hubs
// that start at once over one database each apply a step at most once. The list is append-only:
// never edit a released step.
//
//   1: wearers, episodes, gaps, daily_summaries, in_progress, wearer_status, users, sessions,
//      api_tokens, device_tokens, assignments, access_log (docs/hub.md)
//   2: wearer_overview (the wearers list's 14 days per wearer, kept by triggers on
//      daily_summaries) and its functions
//   3: login_failures (the failed-login limiter shared by every hub over the database)
//   4: episodes.faulty_sensors, in_progress.faulty_sensors (data quality, a bit per sensor)

#include "db/postgres/pg_connection.hpp"

namespace insoled::db::pg {

inline constexpr int hub_schema_version = 4;

// Brings the database to the latest version. Throws pg_error, and std::runtime_error for a
// database newer than this program.
void migrate_hub(connection& c);
// The highest applied version (0 for an empty database).
int hub_version(connection& c);

}  // namespace insoled::db::pg
