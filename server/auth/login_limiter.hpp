#pragma once
// Failed logins counted per key (a user name, or a peer address), with a lockout, in bounded
// memory. Pure logic: time is passed in.
//
// Policy: a key's failures are counted in a window that starts at its first failure and lasts
// login_window_s; the login_max_failures-th failure inside it locks the key for login_lockout_s,
// after which its count starts from zero. A key whose window and lockout have both passed is
// forgotten. At most login_tracked_max keys are held: a new key when full first drops the
// forgotten ones, then the key that would be forgotten first (so a locked key goes only after
// every key that is not). Keys are cut to 256 bytes.
//
// Threading: not thread-safe (auth_service holds it under its lock).

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>

#include "config/auth_limits.hpp"

namespace insoled::server::auth {

// One key's failures, and the policy above as pure functions: this limiter's, and the clinic
// hub's over PostgreSQL (server/hub/pg_login_limiter.hpp, shared by every hub of a database).
struct failure_count {
  double window_start_s = 0;
  int failures = 0;
  double locked_until_s = 0;
};
// When the key may be forgotten (its window and lockout both over).
double forgotten_at_s(const failure_count& e, const config::auth_limits& limits);
// Counts one failure at now_s (a forgotten count starts afresh; a failure while locked is not
// counted).
void count_failure(failure_count& e, double now_s, const config::auth_limits& limits);
// Whole seconds (rounded up) until the key may try again; 0 when it may now.
std::int64_t blocked_for_s(const failure_count& e, double now_s);
// Keys are cut to this many bytes.
inline constexpr std::size_t max_limiter_key_bytes = 256;

class login_limiter {
 public:
  explicit login_limiter(const config::auth_limits& limits);

  // Whole seconds (rounded up) until `key` may try again; 0 when it may now.
  std::int64_t blocked_for_s(std::string_view key, double now_s) const;
  // Counts one failure of `key`.
  void failed(std::string_view key, double now_s);
  // Forgets `key` (after a successful login of that user).
  void forget(std::string_view key);
  std::size_t tracked() const { return entries_.size(); }

 private:
  using entry = failure_count;
  void make_room(double now_s);

  config::auth_limits limits_;
  std::unordered_map<std::string, entry> entries_;
};

}  // namespace insoled::server::auth
