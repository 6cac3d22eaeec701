#include "server/auth/auth_service.hpp"

#include <algorithm>
#include <iostream>
#include <mutex>
#include <unordered_map>

#include "db/connection.hpp"
#include "db/schema.hpp"
#include "db/session_store.hpp"
#include "db/token_store.hpp"
#include "db/transaction.hpp"
#include "db/user_store.hpp"
#include "server/auth/login_limiter.hpp"
#include "server/auth/secret.hpp"

namespace insoled::server::auth {

namespace {

constexpr double session_touch_s = 60;      // the idle expiry is written at most this often
constexpr std::size_t max_log_field = 256;  // access log texts are cut to this
constexpr std::size_t log_batch_rows = 256;
constexpr double log_batch_s = 1;

std::span<const std::byte> bytes(const secret_hash& h) { return {h.data(), h.size()}; }

role role_of(const std::string& text) { return parse_role(text).value_or(role::clinician); }

}  // namespace

bool csrf_ok(const principal& p, std::string_view presented) {
  if (p.token_id) return true;
  return !p.csrf_token.empty() && equal_constant_time(p.csrf_token, presented);
}

struct auth_service::impl {
  impl(const std::string& path, const config::auth_limits& l, password_cost c)
      : limits(l),
        cost(c),
        db(open(path)),
        users(db),
        sessions(db),
        tokens(db),
        log(db),
        dummy_hash(hash_password(random_secret(), c)),
        by_user(l),
        by_addr(l) {}

  static db::connection open(const std::string& path) {
    init_sodium();
    db::connection c(path);
    if (path != ":memory:") c.pragma("journal_mode = WAL");
    db::migrate(c);
    return c;
  }

  double idle_s() const { return limits.session_idle_min * 60; }
  double max_s() const { return limits.session_max_h * 3600; }

  // Writes the pending access log rows. REQUIRES: log_mutex held.
  void flush_log() {
    if (pending.empty()) return;
    try {
      std::lock_guard lock(db_mutex);
      db::transaction tx(db);
      log.append(pending);
      tx.commit();
    } catch (const std::exception& e) {
      std::cerr << "insoled: access log: " << pending.size() << " rows lost: " << e.what() << "\n";
    }
    pending.clear();
    pending_index.clear();
  }

  config::auth_limits limits;
  password_cost cost;

  std::mutex db_mutex;  // guards db and the stores (lock order: log_mutex, then db_mutex)
  db::connection db;
  db::user_store users;
  db::session_store sessions;
  db::token_store tokens;
  db::access_log_store log;

  const std::string dummy_hash;  // checked for unknown users: the same work as a wrong password

  std::mutex limiter_mutex;
  login_limiter by_user;
  login_limiter by_addr;

  std::mutex log_mutex;
  std::vector<db::access_row> pending;
  std::unordered_map<std::string, std::size_t> pending_index;  // the fields' key -> row in pending
};

auth_service::auth_service(const std::string& database_path, const config::auth_limits& limits, password_cost cost)
    : impl_(std::make_unique<impl>(database_path, limits, cost)) {}

auth_service::~auth_service() {
  std::lock_guard lock(impl_->log_mutex);
  impl_->flush_log();
}

std::int64_t auth_service::login_blocked_for_s(std::string_view user, std::string_view remote_addr, double now_s) {
  auto& m = *impl_;
  std::lock_guard lock(m.limiter_mutex);
  return std::max(m.by_user.blocked_for_s(user, now_s), m.by_addr.blocked_for_s(remote_addr, now_s));
}

login_result auth_service::login(std::string_view user, std::string_view password, std::string_view remote_addr,
                                 double now_s) {
  auto& m = *impl_;
  login_result out;
  out.retry_after_s = login_blocked_for_s(user, remote_addr, now_s);
  if (out.retry_after_s > 0) {
    out.result = login_result::outcome::rate_limited;
    return out;
  }
  out.retry_after_s = 0;

  std::optional<db::user_row> row;
  if (valid_user_name(user)) {
    std::lock_guard lock(m.db_mutex);
    row = m.users.find(user);
  }
  // The same Argon2id check whether or not the user exists.
  const bool match = verify_password(row ? row->password_hash : m.dummy_hash, password);
  if (!row || !match) {
    std::lock_guard lock(m.limiter_mutex);
    m.by_user.failed(user, now_s);
    m.by_addr.failed(remote_addr, now_s);
    out.result = login_result::outcome::bad_credentials;
    return out;
  }
  {
    std::lock_guard lock(m.limiter_mutex);
    m.by_user.forget(user);
  }

  out.session_id = random_secret();
  out.csrf_token = random_secret();
  {
    std::lock_guard lock(m.db_mutex);
    db::transaction tx(m.db);
    m.sessions.remove_expired(now_s - m.idle_s(), now_s - m.max_s());
    m.sessions.insert(bytes(hash_secret(out.session_id)), row->id, out.csrf_token, now_s);
    tx.commit();
  }
  out.result = login_result::outcome::ok;
  out.who = principal{row->id, row->name, role_of(row->role), std::nullopt, out.csrf_token};
  return out;
}

std::optional<principal> auth_service::session(std::string_view session_id, double now_s) {
  if (!is_secret_text(session_id)) return std::nullopt;  // not one of ours: no hashing, no lookup
  auto& m = *impl_;
  const auto h = hash_secret(session_id);
  std::lock_guard lock(m.db_mutex);
  const auto s = m.sessions.find(bytes(h));
  if (!s) return std::nullopt;
  if (now_s >= s->last_seen_t_s + m.idle_s() || now_s >= s->created_t_s + m.max_s()) {
    m.sessions.remove(s->id);
    return std::nullopt;
  }
  if (now_s - s->last_seen_t_s >= session_touch_s) m.sessions.touch(s->id, now_s);
  return principal{s->user_id, s->user, role_of(s->role), std::nullopt, s->csrf_token};
}

bool auth_service::logout(std::string_view session_id) {
  if (!is_secret_text(session_id)) return false;
  const auto h = hash_secret(session_id);
  std::lock_guard lock(impl_->db_mutex);
  return impl_->sessions.remove(bytes(h));
}

std::optional<principal> auth_service::bearer(std::string_view token, double now_s) {
  if (!token.starts_with(api_token_prefix) || !is_secret_text(token.substr(api_token_prefix.size())))
    return std::nullopt;
  auto& m = *impl_;
  const auto h = hash_secret(token);
  std::lock_guard lock(m.db_mutex);
  const auto t = m.tokens.find(bytes(h));
  if (!t || t->revoked_t_s || (t->expires_t_s && now_s >= *t->expires_t_s)) return std::nullopt;
  return principal{t->user_id, t->user, role_of(t->role), t->id, {}};
}

std::vector<user_info> auth_service::users() {
  std::lock_guard lock(impl_->db_mutex);
  std::vector<user_info> out;
  for (const auto& u : impl_->users.all()) out.push_back({u.id, u.name, role_of(u.role), u.created_t_s});
  return out;
}

user_info auth_service::add_user(std::string_view name, role r, std::string_view password, double now_s) {
  check_user_name(name);
  check_password(password);
  const std::string hash = hash_password(password, impl_->cost);
  std::lock_guard lock(impl_->db_mutex);
  const auto id = impl_->users.insert(name, role_name(r), hash, now_s);
  if (!id) throw_user_exists(name);
  return {*id, std::string(name), r, now_s};
}

void auth_service::remove_user(std::string_view name) {
  auto& m = *impl_;
  std::lock_guard lock(m.db_mutex);
  db::transaction tx(m.db);
  const auto u = m.users.find(name);
  if (!u) throw_no_user(name);
  if (role_of(u->role) == role::admin && m.users.count_with_role(role_name(role::admin)) <= 1)
    throw_last_admin(u->name);
  m.users.remove(u->id);
  tx.commit();
}

void auth_service::set_password(std::string_view name, std::string_view password) {
  auto& m = *impl_;
  {
    std::lock_guard lock(m.db_mutex);
    if (!m.users.find(name)) throw_no_user(name);  // before the slow hash
  }
  check_password(password);
  const std::string hash = hash_password(password, m.cost);
  std::lock_guard lock(m.db_mutex);
  db::transaction tx(m.db);
  const auto u = m.users.find(name);
  if (!u) throw_no_user(name);
  m.users.set_password_hash(u->id, hash);
  m.sessions.remove_for_user(u->id);
  tx.commit();
}

created_token auth_service::create_token(std::string_view user, std::optional<int> expires_days, double now_s) {
  check_expires_days(expires_days);
  auto& m = *impl_;
  created_token out;
  out.token = std::string(api_token_prefix) + random_secret();
  if (expires_days) out.expires_t_s = now_s + *expires_days * 86400.0;
  std::lock_guard lock(m.db_mutex);
  const auto u = m.users.find(user);
  if (!u) throw_no_user(user);
  out.id = m.tokens.insert(bytes(hash_secret(out.token)), u->id, now_s, out.expires_t_s);
  return out;
}

std::vector<token_info> auth_service::tokens() {
  std::lock_guard lock(impl_->db_mutex);
  std::vector<token_info> out;
  for (const auto& t : impl_->tokens.all()) out.push_back({t.id, t.user, t.created_t_s, t.expires_t_s, t.revoked_t_s});
  return out;
}

void auth_service::revoke_token(std::int64_t id, double now_s) {
  std::lock_guard lock(impl_->db_mutex);
  if (!impl_->tokens.revoke(id, now_s)) throw auth_error(auth_error::kind::not_found, "no token " + std::to_string(id));
}

void auth_service::record_access(const principal& who, std::string_view action, std::string_view wearer_id,
                                 std::string_view remote_addr, double now_s) {
  auto& m = *impl_;
  try {
    db::access_row row;
    row.t_s = now_s;
    row.user_id = who.user_id;
    row.user = who.user;
    row.token_id = who.token_id;
    row.action = action.substr(0, max_log_field);
    row.wearer_id = wearer_id.substr(0, max_log_field);
    row.remote_addr = remote_addr.substr(0, max_log_field);
    std::string key = std::to_string(row.user_id) + '\x1f' + std::to_string(row.token_id.value_or(-1)) + '\x1f' +
                      row.action + '\x1f' + row.wearer_id + '\x1f' + row.remote_addr;
    std::lock_guard lock(m.log_mutex);
    if (!m.pending.empty() && now_s - m.pending.front().t_s >= log_batch_s) m.flush_log();
    const auto [it, added] = m.pending_index.try_emplace(std::move(key), m.pending.size());
    if (added)
      m.pending.push_back(std::move(row));
    else
      ++m.pending[it->second].count;
    if (m.pending.size() >= log_batch_rows) m.flush_log();
  } catch (const std::exception& e) {
    std::cerr << "insoled: access log: " << e.what() << "\n";
  }
}

std::vector<access_entry> auth_service::access_log(double from_s, double to_s, int limit) {
  flush();
  std::lock_guard lock(impl_->db_mutex);
  return impl_->log.between(from_s, to_s, std::clamp(limit, 1, 10000));
}

void auth_service::flush() {
  std::lock_guard lock(impl_->log_mutex);
  impl_->flush_log();
}

std::optional<std::string> auth_service::ensure_admin(double now_s) {
  auto& m = *impl_;
  {
    std::lock_guard lock(m.db_mutex);
    if (m.users.count() > 0) return std::nullopt;
  }
  std::string password = random_secret(15);  // 120 bits, 20 characters
  const std::string hash = hash_password(password, m.cost);
  std::lock_guard lock(m.db_mutex);
  db::transaction tx(m.db);
  if (m.users.count() > 0) return std::nullopt;  // another process was quicker
  m.users.insert("admin", role_name(role::admin), hash, now_s);
  tx.commit();
  return password;
}

}  // namespace insoled::server::auth
