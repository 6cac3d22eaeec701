#include "server/hub/hub_admin.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <stdexcept>

#include "db/postgres/pg_error.hpp"
#include "db/time_zone_file.hpp"
#include "server/auth/password_hash.hpp"
#include "server/auth/secret.hpp"
#include "server/hub/pg_gate.hpp"

namespace insoled::server::hub {

namespace {

db::pg::hash32 hash_of(std::string_view secret) {
  const auto h = auth::hash_secret(secret);
  db::pg::hash32 out;
  std::memcpy(out.data(), h.data(), out.size());
  return out;
}

void check_user_name(const std::string& name) {
  const bool ok = !name.empty() && name.size() <= 64 && std::isalnum(static_cast<unsigned char>(name[0])) &&
                  std::all_of(name.begin(), name.end(), [](char ch) {
                    return (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '.' || ch == '_' || ch == '-';
                  });
  if (!ok)
    throw std::invalid_argument("user names are 1-64 of a-z, 0-9, '.', '_', '-', starting with a letter or digit");
}

std::int64_t user_id_of(db::pg::connection& c, const std::string& user) {
  const auto u = db::pg::find_user(c, user);
  if (!u) throw std::runtime_error("no user " + user);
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
  db::pg::replace_device_token(c, wearer_id, hash_of(token), now_s);
  return token;
}

std::int64_t add_user_checked(db::pg::connection& c, const std::string& name, const std::string& role,
                              const std::string& password, double now_s, bool minimal_cost) {
  auth::init_sodium();
  check_user_name(name);
  if (role != "clinician" && role != "admin") throw std::invalid_argument("the role is clinician or admin");
  if (password.size() < 8 || password.size() > 1024) throw std::invalid_argument("passwords are 8-1024 bytes");
  if (db::pg::find_user(c, name)) throw std::invalid_argument("user " + name + " exists");
  const auto hash =
      auth::hash_password(password, minimal_cost ? auth::password_cost::minimal : auth::password_cost::interactive);
  return db::pg::add_user(c, name, role, hash, now_s);
}

std::string create_api_token(db::pg::connection& c, const std::string& user, std::optional<int> expires_days,
                             double now_s) {
  auth::init_sodium();
  if (expires_days && (*expires_days < 1 || *expires_days > 3650))
    throw std::invalid_argument("--expires-days is 1-3650");
  const auto id = user_id_of(c, user);
  const std::string token = "insoled_" + auth::random_secret();
  std::optional<double> expires;
  if (expires_days) expires = now_s + 86400.0 * *expires_days;
  db::pg::add_api_token(c, id, hash_of(token), now_s, expires);
  return token;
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
  } catch (const db::pg::pg_error& e) {
    if (e.sqlstate() == "23505") return std::nullopt;  // another hub made it first
    throw;
  }
  return password;
}

}  // namespace insoled::server::hub
