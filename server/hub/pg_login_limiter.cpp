#include "server/hub/pg_login_limiter.hpp"

#include <array>

#include "db/postgres/pg_transaction.hpp"
#include "server/auth/login_limiter.hpp"
#include "server/hub/pg_gate.hpp"

namespace insoled::server::hub {

namespace {

std::string key_of(char kind, std::string_view text) {
  static constexpr char hex[] = "0123456789abcdef";
  std::string key{kind, ':'};
  for (const auto b : secret_hash32(text.substr(0, auth::max_limiter_key_bytes))) {
    const auto v = static_cast<unsigned>(b);
    key += hex[v >> 4];
    key += hex[v & 15];
  }
  return key;
}

}  // namespace

pg_login_limiter::pg_login_limiter(db::pg::pool& pool, const config::auth_limits& limits)
    : pool_(pool), limits_(limits) {}

std::int64_t pg_login_limiter::blocked_for_s(std::string_view user, std::string_view address, double now_s) {
  const auto until = pool_.with([&](db::pg::connection& c) {
    return c
        .run("SELECT coalesce(max(locked_until_s), 0) FROM login_failures WHERE key IN ($1, $2)", key_of('u', user),
             key_of('a', address))
        .real(0, 0);
  });
  auth::failure_count e;
  e.locked_until_s = until;
  return auth::blocked_for_s(e, now_s);
}

void pg_login_limiter::failed(std::string_view user, std::string_view address, double now_s) {
  const std::array<std::string, 2> keys = {key_of('u', user), key_of('a', address)};
  pool_.with([&](db::pg::connection& c) {
    db::pg::transaction tx(c);
    for (const auto& key : keys) {
      c.run(
          "INSERT INTO login_failures (key, window_start_s, failures, locked_until_s, forget_at_s) "
          "VALUES ($1, 0, 0, 0, 0) ON CONFLICT (key) DO NOTHING",
          key);
      const auto r =
          c.run("SELECT window_start_s, failures, locked_until_s FROM login_failures WHERE key = $1 FOR UPDATE", key);
      auth::failure_count e;
      e.window_start_s = r.real(0, 0);
      e.failures = static_cast<int>(r.integer(0, 1));
      e.locked_until_s = r.real(0, 2);
      auth::count_failure(e, now_s, limits_);
      c.run(
          "UPDATE login_failures SET window_start_s = $2, failures = $3, locked_until_s = $4, forget_at_s = $5 "
          "WHERE key = $1",
          key, e.window_start_s, static_cast<std::int64_t>(e.failures), e.locked_until_s,
          auth::forgotten_at_s(e, limits_));
    }
    tx.commit();
    // What is over goes, a batch at a time, never waiting for a row another hub holds.
    c.run(
        "DELETE FROM login_failures WHERE key IN (SELECT key FROM login_failures WHERE forget_at_s <= $1 "
        "ORDER BY forget_at_s LIMIT 1000 FOR UPDATE SKIP LOCKED)",
        now_s);
    return 0;
  });
}

void pg_login_limiter::forget_user(std::string_view user) {
  pool_.with([&](db::pg::connection& c) {
    c.run("DELETE FROM login_failures WHERE key = $1", key_of('u', user));
    return 0;
  });
}

}  // namespace insoled::server::hub
