#pragma once
// The hub's access_gate over PostgreSQL (db/postgres/hub_accounts.hpp): users with Argon2id
// passwords, browser sessions, API tokens, the homes' device tokens and the access log, with the
// same rules as the home's server/auth (secrets stored as BLAKE2b-256 hashes only, the same
// answer and work for an unknown user as for a wrong password, failed logins limited per user
// and per address, idle and absolute session expiry). The failed logins are counted in
// PostgreSQL (pg_login_limiter.hpp), shared by every hub over the database.
//
// The admin routes (/users, /tokens, /audit) are served over the same tables
// (pg_account_admin.hpp); wearers, device tokens and assignments are `insoled hub ...`
// (hub_admin.hpp).
//
// Threading: every method from any I/O thread. login() blocks for one Argon2id check.
// Errors: pg_error from the pool propagates (the request answers 500/503); record_access never
// throws (a failed write is logged and dropped).

#include <mutex>
#include <string>
#include <vector>

#include "config/auth_limits.hpp"
#include "db/postgres/hub_accounts.hpp"
#include "db/postgres/pg_pool.hpp"
#include "server/http/access_gate.hpp"
#include "server/hub/pg_account_admin.hpp"
#include "server/hub/pg_login_limiter.hpp"

namespace insoled::server::hub {

// What a home's device token begins with (an API token: auth::api_token_prefix, as at home).
inline constexpr std::string_view device_token_prefix = "insoled_dev_";

// A secret's BLAKE2b-256 hash (server/auth/secret.hpp) as the hub's tables store it.
db::pg::hash32 secret_hash32(std::string_view secret);

class pg_gate final : public http::access_gate {
 public:
  // Lifetime: `pool` outlives the gate.
  pg_gate(db::pg::pool& pool, const config::auth_limits& limits);
  ~pg_gate() override;  // flushes the access log

  http::login_answer login(std::string_view user, std::string_view password, std::string_view remote_address,
                           double now_s) override;
  std::optional<http::caller> session(std::string_view session_id, double now_s) override;
  void logout(std::string_view session_id) override;
  std::optional<http::caller> bearer(std::string_view token, double now_s) override;
  // Buffered: written when a second has passed since the last write, and at destruction.
  void record_access(const http::caller& who, std::string_view action, std::string_view wearer_id,
                     std::string_view remote_address, double now_s) override;
  auth::account_admin* admin_service() override { return &admin_; }
  void flush();

 private:
  db::pg::pool& pool_;
  config::auth_limits limits_;
  std::string dummy_hash_;
  pg_login_limiter limiter_;
  std::mutex log_mutex_;
  std::vector<db::pg::access_row> pending_;
  double last_flush_s_ = 0;
  pg_account_admin admin_;
};

}  // namespace insoled::server::hub
