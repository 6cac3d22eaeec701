#include "server/hub/hub_admin.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <stdexcept>

#include "db/postgres/hub_accounts.hpp"
#include "db/postgres/pg_error.hpp"
#include "db/postgres/pg_transaction.hpp"
#include "db/time_zone_file.hpp"
#include "server/auth/account_admin.hpp"
#include "server/auth/password_hash.hpp"
#include "server/auth/secret.hpp"
#include "server/hub/pg_gate.hpp"

namespace insoled::server::hub {

namespace {

std::int64_t user_id_of(db::pg::connection& c, const std::string& user) {
  const auto u = db::pg::find_user(c, user);
  if (!u) auth::throw_no_user(user);
  return u->id;
}

void check_wearer_exists(db::pg::connection& c, const std::string& wearer_id) {
  if (!db::pg::get_wearer(c, wearer_id)) throw std::runtime_error("no wearer " + wearer_id);
}

}  // namespace

void put_wearer_checked(db::pg::connection& c, const db::pg::wearer_row& w) {
  const auto& id = w.id;
  if (id.empty() || id.size() > 64 || !std::all_of(id.begin(), id.end(), [](char ch) {
        return std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_' || ch == '.';
      }))
    throw std::invalid_argument("wearer ids are 1-64 letters, digits, '.', '-' or '_'");
  if (w.name.empty() || w.name.size() > 200) throw std::invalid_argument("wearer names are 1-200 characters");
  if (w.group != "healthy" && w.group != "patient") throw std::invalid_argument("the group is healthy or patient");
  if (!(w.height_m >= 0.5 && w.height_m <= 2.5)) throw std::invalid_argument("the height is 0.5-2.5 m");
  db::load_time_zone(w.tz);  // throws one line for an unknown zone
  db::pg::put_wearer(c, w);
}

std::string create_device_token(db::pg::connection& c, const std::string& wearer_id, double now_s) {
  auth::init_sodium();
  check_wearer_exists(c, wearer_id);
  const std::string token = std::string(device_token_prefix) + auth::random_secret();
  db::pg::replace_device_token(c, wearer_id, secret_hash32(token), now_s);
  return token;
}

std::int64_t add_user_checked(db::pg::connection& c, const std::string& name, const std::string& role,
                              const std::string& password, double now_s, bool minimal_cost) {
  auth::init_sodium();
  auth::check_user_name(name);
  if (!auth::parse_role(role)) throw std::invalid_argument("the role is clinician or admin");
  auth::check_password(password);
  if (db::pg::find_user(c, name)) auth::throw_user_exists(name);
  const auto hash =
      auth::hash_password(password, minimal_cost ? auth::password_cost::minimal : auth::password_cost::interactive);
  try {
    return db::pg::add_user(c, name, role, hash, now_s);
  } catch (const db::pg::pg_error& e) {
    if (e.sqlstate() == "23505") auth::throw_user_exists(name);  // added meanwhile (another hub)
    throw;
  }
}

auth::created_token create_api_token(db::pg::connection& c, const std::string& user, std::optional<int> expires_days,
                                     double now_s) {
  auth::init_sodium();
  auth::check_expires_days(expires_days);
  const auto id = user_id_of(c, user);
  auth::created_token t;
  t.token = std::string(auth::api_token_prefix) + auth::random_secret();
  if (expires_days) t.expires_t_s = now_s + 86400.0 * *expires_days;
  t.id = db::pg::add_api_token(c, id, secret_hash32(t.token), now_s, t.expires_t_s);
  return t;
}

void assign_checked(db::pg::connection& c, const std::string& user, const std::string& wearer_id) {
  const auto id = user_id_of(c, user);
  check_wearer_exists(c, wearer_id);
  db::pg::assign(c, id, wearer_id);
}

void unassign_checked(db::pg::connection& c, const std::string& user, const std::string& wearer_id) {
  if (!db::pg::unassign(c, user_id_of(c, user), wearer_id))
    throw std::runtime_error(user + " does not follow " + wearer_id);
}

std::optional<std::string> ensure_hub_admin(db::pg::connection& c, double now_s) {
  if (db::pg::count_users(c) > 0) return std::nullopt;
  auth::init_sodium();
  const std::string password = auth::random_secret(15);  // 20 characters
  try {
    add_user_checked(c, "admin", "admin", password, now_s);
  } catch (const auth::auth_error&) {
    return std::nullopt;  // another hub made it first
  }
  return password;
}

void remove_user_checked(db::pg::connection& c, const std::string& name) {
  db::pg::transaction tx(c);
  const auto admins = db::pg::count_admins_locked(c);
  const auto u = db::pg::find_user(c, name);
  if (!u) auth::throw_no_user(name);
  if (u->role == "admin" && admins <= 1) auth::throw_last_admin(name);
  db::pg::remove_user(c, name);  // its sessions, tokens and assignments go with it (ON DELETE CASCADE)
  tx.commit();
}

}  // namespace insoled::server::hub
