#include "db/postgres/hub_accounts.hpp"

#include "db/postgres/pg_transaction.hpp"

namespace insoled::db::pg {

namespace {

// bytea as a parameter in text form: "\x" and hex.
std::string bytea(const hash32& h) {
  static constexpr char hex[] = "0123456789abcdef";
  std::string out = "\\x";
  for (auto b : h) {
    const auto v = static_cast<unsigned>(b);
    out += hex[v >> 4];
    out += hex[v & 15];
  }
  return out;
}

constexpr const char* user_columns = "u.id, u.name, u.role, u.password_hash, u.created_t_s";

user_row user_at(const result& r, int i, int col0) {
  return {r.integer(i, col0), std::string(r.text(i, col0 + 1)), std::string(r.text(i, col0 + 2)),
          std::string(r.text(i, col0 + 3)), r.real(i, col0 + 4)};
}

}  // namespace

std::int64_t add_user(connection& c, const std::string& name, const std::string& role, const std::string& password_hash,
                      double now_s) {
  const auto r = c.run("INSERT INTO users (name, role, password_hash, created_t_s) VALUES ($1,$2,$3,$4) RETURNING id",
                       name, role, password_hash, now_s);
  return r.integer(0, 0);
}

std::optional<user_row> find_user(connection& c, const std::string& name) {
  const auto r = c.run(std::string("SELECT ") + user_columns + " FROM users u WHERE u.name = $1", name);
  if (r.rows() == 0) return std::nullopt;
  return user_at(r, 0, 0);
}

std::optional<user_row> user_by_id(connection& c, std::int64_t id) {
  const auto r = c.run(std::string("SELECT ") + user_columns + " FROM users u WHERE u.id = $1", id);
  if (r.rows() == 0) return std::nullopt;
  return user_at(r, 0, 0);
}

std::vector<user_row> list_users(connection& c) {
  const auto r = c.run(std::string("SELECT ") + user_columns + " FROM users u ORDER BY u.id");
  std::vector<user_row> out;
  for (int i = 0; i < r.rows(); ++i) out.push_back(user_at(r, i, 0));
  return out;
}

bool remove_user(connection& c, const std::string& name) {
  return c.run("DELETE FROM users WHERE name = $1", name).affected() > 0;
}

std::int64_t count_users(connection& c) { return c.run("SELECT count(*) FROM users").integer(0, 0); }

std::int64_t count_admins_locked(connection& c) {
  return c.run("SELECT id FROM users WHERE role = 'admin' FOR UPDATE").rows();
}

void set_password_hash(connection& c, std::int64_t user_id, const std::string& password_hash) {
  transaction tx(c);
  c.run("UPDATE users SET password_hash = $2 WHERE id = $1", user_id, password_hash);
  c.run("DELETE FROM sessions WHERE user_id = $1", user_id);
  tx.commit();
}

void add_session(connection& c, std::int64_t user_id, const hash32& session_hash, const std::string& csrf_token,
                 double now_s) {
  c.run(
      "INSERT INTO sessions (user_id, session_hash, csrf_token, created_t_s, last_seen_t_s) VALUES "
      "($1, $2::bytea, $3, $4, $4)",
      user_id, bytea(session_hash), csrf_token, now_s);
}

std::optional<session_row> find_session(connection& c, const hash32& session_hash) {
  const auto r = c.run(std::string("SELECT s.id, s.csrf_token, s.created_t_s, s.last_seen_t_s, ") + user_columns +
                           " FROM sessions s JOIN users u ON u.id = s.user_id WHERE s.session_hash = $1::bytea",
                       bytea(session_hash));
  if (r.rows() == 0) return std::nullopt;
  return session_row{r.integer(0, 0), user_at(r, 0, 4), std::string(r.text(0, 1)), r.real(0, 2), r.real(0, 3)};
}

void touch_session(connection& c, std::int64_t id, double now_s) {
  c.run("UPDATE sessions SET last_seen_t_s = $2 WHERE id = $1", id, now_s);
}

bool delete_session(connection& c, const hash32& session_hash) {
  return c.run("DELETE FROM sessions WHERE session_hash = $1::bytea", bytea(session_hash)).affected() > 0;
}

std::int64_t add_api_token(connection& c, std::int64_t user_id, const hash32& token_hash, double now_s,
                           std::optional<double> expires_t_s) {
  return c
      .run(
          "INSERT INTO api_tokens (user_id, token_hash, created_t_s, expires_t_s) VALUES ($1,$2::bytea,$3,$4) "
          "RETURNING id",
          user_id, bytea(token_hash), now_s, expires_t_s)
      .integer(0, 0);
}

std::optional<api_token_row> find_api_token(connection& c, const hash32& token_hash) {
  const auto r = c.run(std::string("SELECT t.id, t.created_t_s, t.expires_t_s, t.revoked_t_s, ") + user_columns +
                           " FROM api_tokens t JOIN users u ON u.id = t.user_id WHERE t.token_hash = $1::bytea",
                       bytea(token_hash));
  if (r.rows() == 0) return std::nullopt;
  return api_token_row{r.integer(0, 0), user_at(r, 0, 4), r.real(0, 1), r.real_or_null(0, 2), r.real_or_null(0, 3)};
}

std::vector<api_token_row> list_api_tokens(connection& c) {
  const auto r = c.run(std::string("SELECT t.id, t.created_t_s, t.expires_t_s, t.revoked_t_s, ") + user_columns +
                       " FROM api_tokens t JOIN users u ON u.id = t.user_id ORDER BY t.id");
  std::vector<api_token_row> out;
  for (int i = 0; i < r.rows(); ++i)
    out.push_back({r.integer(i, 0), user_at(r, i, 4), r.real(i, 1), r.real_or_null(i, 2), r.real_or_null(i, 3)});
  return out;
}

bool revoke_api_token(connection& c, std::int64_t id, double now_s) {
  return c.run("UPDATE api_tokens SET revoked_t_s = $2 WHERE id = $1 AND revoked_t_s IS NULL", id, now_s).affected() >
         0;
}

std::int64_t replace_device_token(connection& c, const std::string& wearer_id, const hash32& token_hash, double now_s) {
  transaction tx(c);
  c.run("UPDATE device_tokens SET revoked_t_s = $2 WHERE wearer_id = $1 AND revoked_t_s IS NULL", wearer_id, now_s);
  const auto id = c.run(
                       "INSERT INTO device_tokens (wearer_id, token_hash, created_t_s) VALUES ($1,$2::bytea,$3) "
                       "RETURNING id",
                       wearer_id, bytea(token_hash), now_s)
                      .integer(0, 0);
  tx.commit();
  return id;
}

std::optional<device_token_row> find_device_token(connection& c, const hash32& token_hash) {
  const auto r = c.run("SELECT id, wearer_id, created_t_s, revoked_t_s FROM device_tokens WHERE token_hash = $1::bytea",
                       bytea(token_hash));
  if (r.rows() == 0) return std::nullopt;
  return device_token_row{r.integer(0, 0), std::string(r.text(0, 1)), r.real(0, 2), r.real_or_null(0, 3)};
}

std::vector<device_token_row> list_device_tokens(connection& c) {
  const auto r = c.run("SELECT id, wearer_id, created_t_s, revoked_t_s FROM device_tokens ORDER BY id");
  std::vector<device_token_row> out;
  for (int i = 0; i < r.rows(); ++i)
    out.push_back({r.integer(i, 0), std::string(r.text(i, 1)), r.real(i, 2), r.real_or_null(i, 3)});
  return out;
}

bool revoke_device_token(connection& c, std::int64_t id, double now_s) {
  return c.run("UPDATE device_tokens SET revoked_t_s = $2 WHERE id = $1 AND revoked_t_s IS NULL", id, now_s)
             .affected() > 0;
}

void assign(connection& c, std::int64_t user_id, const std::string& wearer_id) {
  c.run("INSERT INTO assignments (user_id, wearer_id) VALUES ($1,$2) ON CONFLICT DO NOTHING", user_id, wearer_id);
}

bool unassign(connection& c, std::int64_t user_id, const std::string& wearer_id) {
  return c.run("DELETE FROM assignments WHERE user_id = $1 AND wearer_id = $2", user_id, wearer_id).affected() > 0;
}

bool is_assigned(connection& c, std::int64_t user_id, const std::string& wearer_id) {
  return c.run("SELECT 1 FROM assignments WHERE user_id = $1 AND wearer_id = $2", user_id, wearer_id).rows() > 0;
}

std::vector<std::string> assigned_wearers(connection& c, std::int64_t user_id) {
  const auto r = c.run("SELECT wearer_id FROM assignments WHERE user_id = $1 ORDER BY wearer_id", user_id);
  std::vector<std::string> out;
  for (int i = 0; i < r.rows(); ++i) out.emplace_back(r.text(i, 0));
  return out;
}

void append_access(connection& c, const std::vector<access_row>& rows) {
  if (rows.empty()) return;
  std::vector<double> t;
  std::vector<std::int64_t> count, user_id;
  std::vector<std::string> user, token, action, wearer, addr;
  for (const auto& a : rows) {
    t.push_back(a.t_s);
    count.push_back(a.count);
    user_id.push_back(a.user_id);
    user.push_back(a.user);
    token.push_back(a.token_id ? std::to_string(*a.token_id) : "");
    action.push_back(a.action);
    wearer.push_back(a.wearer_id);
    addr.push_back(a.remote_addr);
  }
  c.run(
      "INSERT INTO access_log (t_s, count, user_id, user_name, token_id, action, wearer_id, remote_addr) "
      "SELECT t, n, u, un, nullif(tk, '')::bigint, a, w, r FROM unnest($1::float8[], $2::int[], $3::bigint[], "
      "$4::text[], $5::text[], $6::text[], $7::text[], $8::text[]) AS x(t, n, u, un, tk, a, w, r)",
      array_literal(t), array_literal(count), array_literal(user_id), array_literal(user), array_literal(token),
      array_literal(action), array_literal(wearer), array_literal(addr));
}

std::vector<access_row> access_log(connection& c, double from_s, double to_s, int limit) {
  const auto r = c.run(
      "SELECT t_s, count, user_id, user_name, token_id, action, wearer_id, remote_addr FROM access_log "
      "WHERE t_s >= $1 AND t_s < $2 ORDER BY t_s DESC, id DESC LIMIT $3",
      from_s, to_s, limit);
  std::vector<access_row> out;
  for (int i = 0; i < r.rows(); ++i) {
    access_row a;
    a.t_s = r.real(i, 0);
    a.count = r.integer(i, 1);
    a.user_id = r.integer(i, 2);
    a.user = std::string(r.text(i, 3));
    if (!r.is_null(i, 4)) a.token_id = r.integer(i, 4);
    a.action = std::string(r.text(i, 5));
    a.wearer_id = std::string(r.text(i, 6));
    a.remote_addr = std::string(r.text(i, 7));
    out.push_back(std::move(a));
  }
  return out;
}

}  // namespace insoled::db::pg
