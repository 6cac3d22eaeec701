#pragma once
// Who may read the clinicians' API: users with a role and an Argon2id password, browser sessions
// (cookie + CSRF token) and API tokens for scripts, the failed-login limiter and the access log.
// Everything lives in the daemon's SQLite file (tables of schema version 5, db/schema.hpp).
//
// Secrets: session ids, CSRF tokens and API tokens are 256 random bits from libsodium, encoded
// base64url without padding (43 characters; API tokens carry the prefix "insoled_"). Only their
// BLAKE2b-256 hashes are stored and they are found by hash, so the database never holds a usable
// secret and no comparison runs over secret bytes. Passwords are stored as crypto_pwhash_str
// (Argon2id, OPSLIMIT/MEMLIMIT_INTERACTIVE: 64 MiB and about 0.2 s of CPU per hash or check on
// this machine, BENCHMARKS.md).
//
// Time: every `now_s` is seconds since the Unix epoch (UTC), passed in by the caller (tests
// inject it; the server passes the wall clock). Nothing here sleeps or reads a clock.
//
// Errors: besides what each function names, any of them may throw db::sqlite_error when the
// database fails (SQLITE_BUSY after the busy timeout while another process writes, a full disk):
// an HTTP layer answers 503.
//
// Threading: every member function is thread-safe. login() and the password operations block for
// one Argon2id computation (about 0.2 s) and at most one runs at a time in the process (64 MiB
// bound): call them off the I/O threads. session() and bearer() are short (one indexed SQLite
// query under one lock, about 6 us), record_access() usually only appends to a memory buffer.

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "config/auth_limits.hpp"
#include "server/auth/account_admin.hpp"
#include "server/auth/password_hash.hpp"

namespace insoled::server::auth {

// Who made a request. From a session: token_id empty, csrf_token the session's CSRF token. From an
// API token: token_id set, csrf_token empty.
struct principal {
  std::int64_t user_id = 0;
  std::string user;
  role r = role::clinician;
  std::optional<std::int64_t> token_id;
  std::string csrf_token;  // empty for bearer
};

// May `p` manage users and tokens and read the access log?
inline bool is_admin(const principal& p) { return p.r == role::admin; }

// True when `p` came from an API token (no CSRF token applies: browsers never send a bearer header
// on their own) or `presented` equals the session's CSRF token (compared in constant time).
bool csrf_ok(const principal& p, std::string_view presented);

struct login_result {
  enum class outcome { ok, bad_credentials, rate_limited };
  outcome result = outcome::bad_credentials;
  std::string session_id;          // ok: the cookie's value (the only copy; stored as a hash)
  std::string csrf_token;          // ok: to hand to the page (also in principal.csrf_token)
  std::int64_t retry_after_s = 0;  // rate_limited: whole seconds until a new attempt is counted
  std::optional<principal> who;    // ok only
};

class auth_service final : public account_admin {
 public:
  // Opens its own connection to the SQLite file at `database_path` (":memory:" for a private
  // database, e.g. when storage.database is empty) and migrates it to the latest schema.
  // Throws db::sqlite_error / std::runtime_error when the file cannot be opened or migrated, and
  // std::runtime_error when libsodium cannot be initialised. `cost`: password_cost::minimal only
  // in tests (fast logins), and then for every hash of that database.
  auth_service(const std::string& database_path, const config::auth_limits& limits = {},
               password_cost cost = password_cost::interactive);
  ~auth_service() override;
  auth_service(const auth_service&) = delete;
  auth_service& operator=(const auth_service&) = delete;

  // --- logins and sessions ---

  // Checks the password and opens a session. Unknown user and wrong password give the same
  // answer after the same work (a dummy hash is checked). After limits.login_max_failures failed
  // attempts within login_window_s for one user name or from one address, attempts for that name
  // or from that address are answered rate_limited for login_lockout_s, without checking the
  // password. `remote_addr` is the peer's address as text (IPv6: whatever prefix the caller
  // chooses to key on). Blocking (one Argon2id check).
  login_result login(std::string_view user, std::string_view password, std::string_view remote_addr, double now_s);
  // Whole seconds until login() counts an attempt for `user` from `remote_addr` again; 0 when it
  // would check the password now. Never blocks beyond the limiter's mutex (no hashing, no SQL).
  std::int64_t login_blocked_for_s(std::string_view user, std::string_view remote_addr, double now_s);

  // The session's principal, or nullopt when unknown, idle longer than session_idle_min or older
  // than session_max_h (then it is deleted). Refreshes the idle expiry (written at most once a
  // minute per session, so the idle expiry may come up to 60 s early). The role and user are read
  // afresh: a removed user's sessions end at once.
  std::optional<principal> session(std::string_view session_id, double now_s);

  // Ends the session; false when there was none.
  bool logout(std::string_view session_id);

  // The API token's principal, or nullopt when unknown, revoked, expired or its user removed.
  std::optional<principal> bearer(std::string_view token, double now_s);

  // --- admin operations (the HTTP layer checks is_admin first; the CLI runs them directly) ---

  std::vector<user_info> users() override;
  // Throws auth_error (invalid_name, weak_password, already_exists). Blocking (one hash).
  user_info add_user(std::string_view name, role r, std::string_view password, double now_s) override;
  // Removes the user, its sessions and its tokens (the access log keeps the name). Throws
  // auth_error (not_found, last_admin).
  void remove_user(std::string_view name) override;
  // Sets the password and ends the user's sessions. Throws auth_error (not_found, weak_password).
  // Blocking (one hash).
  void set_password(std::string_view name, std::string_view password) override;

  // `expires_days` empty: never expires. Throws auth_error (not_found, invalid_value).
  created_token create_token(std::string_view user, std::optional<int> expires_days, double now_s) override;
  std::vector<token_info> tokens() override;  // every token, revoked and expired ones included, by id
  // Revokes the token at once (its row stays, for the list). Throws auth_error (not_found).
  void revoke_token(std::int64_t id, double now_s) override;

  // --- access log ---

  // Notes that `who` did `action` (on `wearer_id`, empty if none) from `remote_addr`. Buffered:
  // written within about a second (on a later call with a later now_s, on access_log() or
  // flush(), and at destruction); identical accesses in one batch fold into one row. Never throws
  // (a failed write is logged to stderr and dropped).
  void record_access(const principal& who, std::string_view action, std::string_view wearer_id,
                     std::string_view remote_addr, double now_s);
  // Rows with from_s <= t_s < to_s, newest first, at most `limit` (1..10000). Flushes first.
  std::vector<access_entry> access_log(double from_s, double to_s, int limit) override;
  void flush();

  // --- first start ---

  // When the database has no user at all, creates `admin` (role admin) with a random password of
  // 20 characters and returns that password (the only time it is known); otherwise nullopt.
  std::optional<std::string> ensure_admin(double now_s);

 private:
  struct impl;
  std::unique_ptr<impl> impl_;
};

}  // namespace insoled::server::auth
