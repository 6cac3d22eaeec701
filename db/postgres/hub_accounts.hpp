#pragma once
// The hub's accounts as rows: clinicians and admins, browser sessions, API tokens, the homes'
// device tokens, which clinician follows which wearer, and the access log. Secrets arrive
// already hashed (32 bytes, server/auth/secret.hpp); the rules (expiry, roles, who may see whom)
// are server/hub's.
//
// Threading: as the connection. Errors: pg_error (23505 unique violation: a name or a live
// device token that exists; 23503: an unknown user or wearer).

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "db/postgres/pg_connection.hpp"

namespace insoled::db::pg {

using hash32 = std::array<std::byte, 32>;

struct user_row {
  std::int64_t id = 0;
  std::string name;
  std::string role;  // "clinician" or "admin"
  std::string password_hash;
  double created_t_s = 0;
};

std::int64_t add_user(connection& c, const std::string& name, const std::string& role, const std::string& password_hash,
                      double now_s);
std::optional<user_row> find_user(connection& c, const std::string& name);
std::optional<user_row> user_by_id(connection& c, std::int64_t id);
std::vector<user_row> list_users(connection& c);
bool remove_user(connection& c, const std::string& name);
std::int64_t count_users(connection& c);
// Admins, their rows locked until the transaction ends (FOR UPDATE): removing one may not race
// another hub removing the other.
std::int64_t count_admins_locked(connection& c);
// The new hash, and every session of the user ended.
void set_password_hash(connection& c, std::int64_t user_id, const std::string& password_hash);

// Sessions: the row's user with the session's id and CSRF token.
struct session_row {
  std::int64_t id = 0;
  user_row user;
  std::string csrf_token;
  double created_t_s = 0;
  double last_seen_t_s = 0;
};
void add_session(connection& c, std::int64_t user_id, const hash32& session_hash, const std::string& csrf_token,
                 double now_s);
std::optional<session_row> find_session(connection& c, const hash32& session_hash);
void touch_session(connection& c, std::int64_t id, double now_s);
bool delete_session(connection& c, const hash32& session_hash);

struct api_token_row {
  std::int64_t id = 0;
  user_row user;
  double created_t_s = 0;
  std::optional<double> expires_t_s, revoked_t_s;
};
std::int64_t add_api_token(connection& c, std::int64_t user_id, const hash32& token_hash, double now_s,
                           std::optional<double> expires_t_s);
std::optional<api_token_row> find_api_token(connection& c, const hash32& token_hash);
std::vector<api_token_row> list_api_tokens(connection& c);            // every one, by id
bool revoke_api_token(connection& c, std::int64_t id, double now_s);  // false: none, or revoked already

struct device_token_row {
  std::int64_t id = 0;
  std::string wearer_id;
  double created_t_s = 0;
  std::optional<double> revoked_t_s;
};
// Revokes the wearer's live token (if any) and adds this one, in one transaction.
std::int64_t replace_device_token(connection& c, const std::string& wearer_id, const hash32& token_hash, double now_s);
std::optional<device_token_row> find_device_token(connection& c, const hash32& token_hash);
std::vector<device_token_row> list_device_tokens(connection& c);
bool revoke_device_token(connection& c, std::int64_t id, double now_s);

// Assignments: clinician `user_id` follows `wearer_id`.
void assign(connection& c, std::int64_t user_id, const std::string& wearer_id);
bool unassign(connection& c, std::int64_t user_id, const std::string& wearer_id);
bool is_assigned(connection& c, std::int64_t user_id, const std::string& wearer_id);
std::vector<std::string> assigned_wearers(connection& c, std::int64_t user_id);

struct access_row {
  double t_s = 0;
  std::int64_t count = 1;
  std::int64_t user_id = 0;
  std::string user;
  std::optional<std::int64_t> token_id;
  std::string action, wearer_id, remote_addr;
};
void append_access(connection& c, const std::vector<access_row>& rows);
// Newest first.
std::vector<access_row> access_log(connection& c, double from_s, double to_s, int limit);

}  // namespace insoled::db::pg
