#pragma once
// The hub's failed-login limiter, in PostgreSQL (table login_failures, hub schema 3), so that
// every hub over one database counts the same failures: a clinic's hubs behind a load balancer
// lock a user name or an address after http.login_max_failures failures within
// http.login_window_s, whichever hub each attempt reached. The policy is the home's
// (server/auth/login_limiter.hpp: count_failure); only where the counts live differs.
//
// Keys are "u:" or "a:" and the hex BLAKE2b-256 of the user name or address (cut to 256 bytes
// first): no name is stored in the clear, and any bytes a peer sends fit. Each failure is one
// transaction holding the two rows' locks in a fixed order (user, then address), so concurrent
// failures at several hubs neither lose a count nor deadlock. Rows whose window and lockout are
// over are deleted as failures come (a bounded batch, skipping rows another hub holds), so the
// table holds the keys of the last http.login_window_s (or lockout) only; http.login_tracked_max
// does not apply here.
//
// Threading: any thread. Errors: pg_error from the pool (the login answers 503).
// Lifetime: `pool` outlives the limiter.

#include <cstdint>
#include <string>
#include <string_view>

#include "config/auth_limits.hpp"
#include "db/postgres/pg_pool.hpp"

namespace insoled::server::hub {

class pg_login_limiter {
 public:
  pg_login_limiter(db::pg::pool& pool, const config::auth_limits& limits);

  // Whole seconds until a login for `user` from `address` is counted again: the longer of the
  // two keys' lockouts; 0 when it may be tried now.
  std::int64_t blocked_for_s(std::string_view user, std::string_view address, double now_s);
  // Counts one failure for the user name and one for the address.
  void failed(std::string_view user, std::string_view address, double now_s);
  // After a successful login: the user name's count goes (the address's stays).
  void forget_user(std::string_view user);

 private:
  db::pg::pool& pool_;
  config::auth_limits limits_;
};

}  // namespace insoled::server::hub
