#include "server/hub/pg_account_admin.hpp"

#include <algorithm>

#include "db/postgres/hub_accounts.hpp"
#include "db/postgres/pg_transaction.hpp"
#include "server/hub/hub_admin.hpp"

namespace insoled::server::hub {

namespace {

auth::user_info info_of(const db::pg::user_row& u) {
  return {u.id, u.name, auth::parse_role(u.role).value_or(auth::role::clinician), u.created_t_s};
}

}  // namespace

pg_account_admin::pg_account_admin(db::pg::pool& pool, std::function<void()> flush_log, auth::password_cost cost)
    : pool_(pool), flush_log_(std::move(flush_log)), cost_(cost) {}

std::vector<auth::user_info> pg_account_admin::users() {
  return pool_.with([](db::pg::connection& c) {
    std::vector<auth::user_info> out;
    for (const auto& u : db::pg::list_users(c)) out.push_back(info_of(u));
    return out;
  });
}

auth::user_info pg_account_admin::add_user(std::string_view name, auth::role r, std::string_view password,
                                           double now_s) {
  auth::check_user_name(name);  // before the slow hash and the database
  auth::check_password(password);
  const std::string n(name);
  return pool_.with([&](db::pg::connection& c) {
    const auto id = add_user_checked(c, n, std::string(auth::role_name(r)), std::string(password), now_s,
                                     cost_ == auth::password_cost::minimal);
    return auth::user_info{id, n, r, now_s};
  });
}

void pg_account_admin::remove_user(std::string_view name) {
  const std::string n(name);
  pool_.with([&](db::pg::connection& c) {
    remove_user_checked(c, n);
    return 0;
  });
}

void pg_account_admin::set_password(std::string_view name, std::string_view password) {
  const std::string n(name);
  const bool known = pool_.with([&](db::pg::connection& c) { return db::pg::find_user(c, n).has_value(); });
  if (!known) auth::throw_no_user(n);  // before the slow hash
  auth::check_password(password);
  const auto hash = auth::hash_password(password, cost_);
  pool_.with([&](db::pg::connection& c) {
    const auto u = db::pg::find_user(c, n);
    if (!u) auth::throw_no_user(n);
    db::pg::set_password_hash(c, u->id, hash);
    return 0;
  });
}

auth::created_token pg_account_admin::create_token(std::string_view user, std::optional<int> expires_days,
                                                   double now_s) {
  return pool_.with([&](db::pg::connection& c) { return create_api_token(c, std::string(user), expires_days, now_s); });
}

std::vector<auth::token_info> pg_account_admin::tokens() {
  return pool_.with([](db::pg::connection& c) {
    std::vector<auth::token_info> out;
    for (const auto& t : db::pg::list_api_tokens(c))
      out.push_back({t.id, t.user.name, t.created_t_s, t.expires_t_s, t.revoked_t_s});
    return out;
  });
}

void pg_account_admin::revoke_token(std::int64_t id, double now_s) {
  const bool done = pool_.with([&](db::pg::connection& c) { return db::pg::revoke_api_token(c, id, now_s); });
  if (!done) throw auth::auth_error(auth::auth_error::kind::not_found, "no token " + std::to_string(id));
}

std::vector<auth::access_entry> pg_account_admin::access_log(double from_s, double to_s, int limit) {
  if (flush_log_) flush_log_();
  return pool_.with([&](db::pg::connection& c) {
    std::vector<auth::access_entry> out;
    for (const auto& a : db::pg::access_log(c, from_s, to_s, std::clamp(limit, 1, 10000))) {
      auth::access_entry e;
      e.t_s = a.t_s;
      e.count = a.count;
      e.user_id = a.user_id;
      e.user = a.user;
      e.token_id = a.token_id;
      e.action = a.action;
      e.wearer_id = a.wearer_id;
      e.remote_addr = a.remote_addr;
      out.push_back(std::move(e));
    }
    return out;
  });
}

}  // namespace insoled::server::hub
