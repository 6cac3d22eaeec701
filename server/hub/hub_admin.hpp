#pragma once
// The hub's administration, for `insoled hub wearer|device-token|user|token|assign` (server/cli):
// wearers, the homes' device tokens, users, API tokens, and which clinician follows whom, each
// checked here (names, groups, zones, heights, passwords) before it reaches PostgreSQL.
//
// Threading: one thread. Errors: std::invalid_argument or auth::auth_error (one line) for a bad
// value, std::runtime_error (auth_error for a user) for a missing user or wearer, db::pg::pg_error from the database.

#include <optional>
#include <string>
#include <vector>

#include "db/postgres/hub_accounts.hpp"
#include "db/postgres/hub_records.hpp"
#include "db/postgres/pg_connection.hpp"
#include "server/auth/account_admin.hpp"

namespace insoled::server::hub {

// Adds the wearer or updates it (same id). Checks id ([A-Za-z0-9._-], 1-64), name (1-200), group
// (healthy, patient), tz (a zone the system knows), height (0.5-2.5 m).
void put_wearer_checked(db::pg::connection& c, const db::pg::wearer_row& w);

// A new device token for the wearer (the previous one, if any, revoked): shown once, stored as
// its hash. Throws std::runtime_error for an unknown wearer.
std::string create_device_token(db::pg::connection& c, const std::string& wearer_id, double now_s);

// Users: names and passwords by the rules of server/auth/account_admin.hpp (auth_error:
// invalid_name, weak_password, already_exists), role clinician or admin (std::invalid_argument),
// hashed with Argon2id (`minimal_cost` only in tests).
std::int64_t add_user_checked(db::pg::connection& c, const std::string& name, const std::string& role,
                              const std::string& password, double now_s, bool minimal_cost = false);
// Removes a user with its sessions, tokens and assignments, in one transaction that locks the
// admins' rows first, so that two hubs (or a hub and the command line) can never remove the last
// two admins at once. auth_error: not_found, last_admin.
void remove_user_checked(db::pg::connection& c, const std::string& name);
// A new API token of the user ("insoled_..."), shown once. auth_error: not_found, invalid_value.
auth::created_token create_api_token(db::pg::connection& c, const std::string& user, std::optional<int> expires_days,
                                     double now_s);
// Clinician `user` follows `wearer_id`. Throws std::runtime_error for an unknown user or wearer.
void assign_checked(db::pg::connection& c, const std::string& user, const std::string& wearer_id);
void unassign_checked(db::pg::connection& c, const std::string& user, const std::string& wearer_id);

// On a first start (no user at all): `admin` with a random password, returned once.
std::optional<std::string> ensure_hub_admin(db::pg::connection& c, double now_s);

}  // namespace insoled::server::hub
