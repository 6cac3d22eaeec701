#include "db/token_store.hpp"

#include "db/connection.hpp"

namespace insoled::db {

namespace {

constexpr const char* columns =
    "SELECT t.id, t.user_id, u.name, u.role, t.created_t_s, t.expires_t_s, t.revoked_t_s "
    "FROM api_tokens t JOIN users u ON u.id = t.user_id ";

std::optional<double> optional_double(const statement& st, int col) {
  if (st.column_is_null(col)) return std::nullopt;
  return st.column_double(col);
}

token_row read_token(const statement& st) {
  return {st.column_int64(0),  st.column_int64(1),     st.column_text(2),     st.column_text(3),
          st.column_double(4), optional_double(st, 5), optional_double(st, 6)};
}

}  // namespace

token_store::token_store(connection& db)
    : db_(db),
      insert_(db, "INSERT INTO api_tokens (token_hash, user_id, created_t_s, expires_t_s) VALUES (?1, ?2, ?3, ?4)"),
      find_(db, std::string(columns) + "WHERE t.token_hash = ?1"),
      all_(db, std::string(columns) + "ORDER BY t.id"),
      exists_(db, "SELECT 1 FROM api_tokens WHERE id = ?1"),
      revoke_(db, "UPDATE api_tokens SET revoked_t_s = ?2 WHERE id = ?1 AND revoked_t_s IS NULL") {}

std::int64_t token_store::insert(std::span<const std::byte> token_hash, std::int64_t user_id, double created_t_s,
                                 std::optional<double> expires_t_s) {
  insert_.bind(1, token_hash).bind(2, user_id).bind(3, created_t_s);
  if (expires_t_s)
    insert_.bind(4, *expires_t_s);
  else
    insert_.bind_null(4);
  insert_.run();
  return db_.last_insert_rowid();
}

std::optional<token_row> token_store::find(std::span<const std::byte> token_hash) {
  reset_on_exit r(find_);
  find_.bind(1, token_hash);
  if (!find_.step()) return std::nullopt;
  return read_token(find_);
}

std::vector<token_row> token_store::all() {
  reset_on_exit r(all_);
  std::vector<token_row> out;
  while (all_.step()) out.push_back(read_token(all_));
  return out;
}

bool token_store::revoke(std::int64_t id, double now_s) {
  {
    reset_on_exit r(exists_);
    exists_.bind(1, id);
    if (!exists_.step()) return false;
  }
  revoke_.bind(1, id).bind(2, now_s);
  revoke_.run();
  return true;
}

}  // namespace insoled::db
