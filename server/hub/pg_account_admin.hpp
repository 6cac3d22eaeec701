#pragma once
// The hub's user administration over PostgreSQL, for the admin routes (/users, /tokens, /audit,
// server/http/admin_routes.hpp) as at home: the same rules (server/auth/account_admin.hpp), the
// same answers. Users, sessions and API tokens are db/postgres/hub_accounts.hpp's rows; removing
// the last admin is refused under a row lock, so two hubs cannot each remove one of the last two.
// The hub's own parts (wearers, device tokens, assignments) stay with `insoled hub`
// (hub_admin.hpp).
//
// Threading: every method from any thread (one pooled connection each). add_user and
// set_password block for one Argon2id hash. Errors: auth_error; pg_error from the pool.
// Lifetime: `pool` outlives the object; `flush_log` (the gate's buffered access log, written
// before /audit reads it) is called from any thread.

#include <functional>

#include "db/postgres/pg_pool.hpp"
#include "server/auth/account_admin.hpp"
#include "server/auth/password_hash.hpp"

namespace insoled::server::hub {

class pg_account_admin final : public auth::account_admin {
 public:
  pg_account_admin(db::pg::pool& pool, std::function<void()> flush_log,
                   auth::password_cost cost = auth::password_cost::interactive);

  std::vector<auth::user_info> users() override;
  auth::user_info add_user(std::string_view name, auth::role r, std::string_view password, double now_s) override;
  void remove_user(std::string_view name) override;
  void set_password(std::string_view name, std::string_view password) override;
  auth::created_token create_token(std::string_view user, std::optional<int> expires_days, double now_s) override;
  std::vector<auth::token_info> tokens() override;
  void revoke_token(std::int64_t id, double now_s) override;
  std::vector<auth::access_entry> access_log(double from_s, double to_s, int limit) override;

 private:
  db::pg::pool& pool_;
  std::function<void()> flush_log_;
  auth::password_cost cost_;
};

}  // namespace insoled::server::hub
