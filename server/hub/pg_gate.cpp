#include "server/hub/pg_gate.hpp"

#include <algorithm>
#include <cstring>

#include "server/auth/password_hash.hpp"
#include "server/auth/secret.hpp"
#include "server/base/log.hpp"

namespace insoled::server::hub {

namespace {

constexpr double session_touch_s = 60;

http::caller caller_of(const db::pg::user_row& u, std::optional<std::int64_t> token_id, std::string csrf) {
  http::caller c;
  c.user_id = u.id;
  c.user = u.name;
  c.role = u.role == "admin" ? http::caller_role::admin : http::caller_role::clinician;
  c.token_id = token_id;
  c.csrf_token = std::move(csrf);
  return c;
}

}  // namespace

db::pg::hash32 secret_hash32(std::string_view secret) {
  const auto h = auth::hash_secret(secret);
  db::pg::hash32 out;
  std::memcpy(out.data(), h.data(), out.size());
  return out;
}

pg_gate::pg_gate(db::pg::pool& pool, const config::auth_limits& limits)
    : pool_(pool), limits_(limits), limiter_(pool, limits), admin_(pool, [this] { flush(); }) {
  auth::init_sodium();
  dummy_hash_ = auth::hash_password(auth::random_secret(), auth::password_cost::interactive);
}

pg_gate::~pg_gate() { flush(); }

http::login_answer pg_gate::login(std::string_view user, std::string_view password, std::string_view remote_address,
                                  double now_s) {
  http::login_answer out;
  if (const auto wait = limiter_.blocked_for_s(user, remote_address, now_s); wait > 0) {
    out.result = http::login_answer::outcome::rate_limited;
    out.retry_after_s = static_cast<double>(wait);
    return out;
  }
  std::optional<db::pg::user_row> row;
  if (!user.empty() && user.size() <= 64)
    row = pool_.with([&](db::pg::connection& c) { return db::pg::find_user(c, std::string(user)); });
  // The same Argon2id check whether or not the user exists.
  const bool match = auth::verify_password(row ? row->password_hash : dummy_hash_, password);
  if (!row || !match) {
    limiter_.failed(user, remote_address, now_s);
    out.result = http::login_answer::outcome::bad_credentials;
    return out;
  }
  limiter_.forget_user(user);
  out.session_id = auth::random_secret();
  out.csrf_token = auth::random_secret();
  const double idle_s = limits_.session_idle_min * 60, max_s = limits_.session_max_h * 3600;
  pool_.with([&](db::pg::connection& c) {
    c.run("DELETE FROM sessions WHERE last_seen_t_s < $1 OR created_t_s < $2", now_s - idle_s, now_s - max_s);
    db::pg::add_session(c, row->id, secret_hash32(out.session_id), out.csrf_token, now_s);
    return 0;
  });
  out.result = http::login_answer::outcome::ok;
  out.who = caller_of(*row, std::nullopt, out.csrf_token);
  return out;
}

std::optional<http::caller> pg_gate::session(std::string_view session_id, double now_s) {
  if (!auth::is_secret_text(session_id)) return std::nullopt;  // not one of ours: no hashing, no query
  const auto h = secret_hash32(session_id);
  return pool_.with([&](db::pg::connection& c) -> std::optional<http::caller> {
    const auto s = db::pg::find_session(c, h);
    if (!s) return std::nullopt;
    if (now_s >= s->last_seen_t_s + limits_.session_idle_min * 60 ||
        now_s >= s->created_t_s + limits_.session_max_h * 3600) {
      db::pg::delete_session(c, h);
      return std::nullopt;
    }
    if (now_s - s->last_seen_t_s >= session_touch_s) db::pg::touch_session(c, s->id, now_s);
    return caller_of(s->user, std::nullopt, s->csrf_token);
  });
}

void pg_gate::logout(std::string_view session_id) {
  if (!auth::is_secret_text(session_id)) return;
  const auto h = secret_hash32(session_id);
  pool_.with([&](db::pg::connection& c) { return db::pg::delete_session(c, h); });
}

std::optional<http::caller> pg_gate::bearer(std::string_view token, double now_s) {
  // The shape tells the two kinds apart: a device token is the device prefix and a secret, an API
  // token "insoled_" and a secret, so an API token whose secret begins with "dev_" (one in 64^4)
  // is still an API token (it is 12 characters shorter than a device token).
  using auth::api_token_prefix;
  const bool device =
      token.starts_with(device_token_prefix) && auth::is_secret_text(token.substr(device_token_prefix.size()));
  if (!device && !(token.starts_with(api_token_prefix) && auth::is_secret_text(token.substr(api_token_prefix.size()))))
    return std::nullopt;
  const auto h = secret_hash32(token);
  if (device)
    return pool_.with([&](db::pg::connection& c) -> std::optional<http::caller> {
      const auto t = db::pg::find_device_token(c, h);
      if (!t || t->revoked_t_s) return std::nullopt;
      http::caller who;
      who.token_id = t->id;
      who.device_wearer_id = t->wearer_id;
      return who;
    });
  return pool_.with([&](db::pg::connection& c) -> std::optional<http::caller> {
    const auto t = db::pg::find_api_token(c, h);
    if (!t || t->revoked_t_s || (t->expires_t_s && now_s >= *t->expires_t_s)) return std::nullopt;
    return caller_of(t->user, t->id, {});
  });
}

void pg_gate::record_access(const http::caller& who, std::string_view action, std::string_view wearer_id,
                            std::string_view remote_address, double now_s) {
  bool due = false;
  {
    std::lock_guard lock(log_mutex_);
    auto same = [&](const db::pg::access_row& a) {
      return a.user_id == who.user_id && a.token_id == who.token_id && a.action == action && a.wearer_id == wearer_id &&
             a.remote_addr == remote_address;
    };
    const auto it = std::find_if(pending_.begin(), pending_.end(), same);
    if (it != pending_.end())
      ++it->count;
    else if (pending_.size() < 10000)
      pending_.push_back({now_s, 1, who.user_id, who.user, who.token_id, std::string(action), std::string(wearer_id),
                          std::string(remote_address)});
    due = now_s - last_flush_s_ >= 1;
    if (due) last_flush_s_ = now_s;
  }
  if (due) flush();
}

void pg_gate::flush() {
  std::vector<db::pg::access_row> rows;
  {
    std::lock_guard lock(log_mutex_);
    rows.swap(pending_);
  }
  if (rows.empty()) return;
  try {
    pool_.with([&](db::pg::connection& c) {
      db::pg::append_access(c, rows);
      return 0;
    });
  } catch (const std::exception& e) {
    log(log_level::error, "hub: access log: ", rows.size(), " rows not written: ", e.what());
  }
}

}  // namespace insoled::server::hub
