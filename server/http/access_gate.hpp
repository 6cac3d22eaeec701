#pragma once
// Who is calling: the server's seam to authentication (users, passwords, sessions, tokens, the
// access log live in server/auth/). The routes ask this interface only; the daemon
// hands in the adapter over auth::auth_service, tests may hand in their own.
//
// Threading: every method may be called from any I/O thread at once.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace insoled::server::auth {
class account_admin;
}

namespace insoled::server::http {

enum class caller_role { clinician, admin };

struct caller {
  std::int64_t user_id = 0;
  std::string user;
  caller_role role = caller_role::clinician;
  std::optional<std::int64_t> token_id;  // set for an API token
  std::string csrf_token;                // the session's; empty for a token
  // Set for a home's device token (the clinic hub): it may write this wearer's record through
  // POST /api/v1/ingest and do nothing else; user and user_id are then empty and 0.
  std::string device_wearer_id;
};

struct login_answer {
  enum class outcome { ok, bad_credentials, rate_limited } result = outcome::bad_credentials;
  std::string session_id;    // ok: the cookie's value
  std::string csrf_token;    // ok: what state-changing requests must echo in X-CSRF-Token
  double retry_after_s = 0;  // rate_limited
  caller who;                // ok
};

class access_gate {
 public:
  virtual ~access_gate() = default;
  virtual login_answer login(std::string_view user, std::string_view password, std::string_view remote_address,
                             double now_s) = 0;
  // Seconds until a login for `user` from `remote_address` is counted again (> 0: login() would
  // answer rate_limited without checking a password), if the gate knows it without blocking
  // (no hashing, no database); nullopt when it cannot say so cheaply. The server then answers a
  // locked-out login on its I/O thread, so that a flood of them never queues for the password
  // workers ahead of a legitimate login.
  virtual std::optional<double> login_locked_for_s(std::string_view /*user*/, std::string_view /*remote_address*/,
                                                   double /*now_s*/) {
    return std::nullopt;
  }
  // A live session (its idle expiry refreshed), or nothing.
  virtual std::optional<caller> session(std::string_view session_id, double now_s) = 0;
  virtual void logout(std::string_view session_id) = 0;
  // An API token's caller, or (at the hub) a device token's, or nothing.
  virtual std::optional<caller> bearer(std::string_view token, double now_s) = 0;
  // The access log: `who` read or exported `action` ("summaries", "episodes", ...) of a wearer.
  virtual void record_access(const caller& who, std::string_view action, std::string_view wearer_id,
                             std::string_view remote_address, double now_s) = 0;
  // The service behind the admin routes (/users, /tokens, /audit); null: those answer 501.
  virtual auth::account_admin* admin_service() { return nullptr; }
};

}  // namespace insoled::server::http
