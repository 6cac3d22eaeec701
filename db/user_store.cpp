#include "db/user_store.hpp"

#include "db/connection.hpp"

namespace insoled::db {

namespace {

user_row read_user(const statement& st) {
  return {st.column_int64(0), st.column_text(1), st.column_text(2), st.column_text(3), st.column_double(4)};
}

}  // namespace

user_store::user_store(connection& db)
    : db_(db),
      find_(db, "SELECT id, name, role, password_hash, created_t_s FROM users WHERE name = ?1"),
      all_(db, "SELECT id, name, role, password_hash, created_t_s FROM users ORDER BY id"),
      count_(db, "SELECT COUNT(*) FROM users"),
      count_role_(db, "SELECT COUNT(*) FROM users WHERE role = ?1"),
      insert_(db,
              "INSERT INTO users (name, role, password_hash, created_t_s) VALUES (?1, ?2, ?3, ?4) "
              "ON CONFLICT (name) DO NOTHING"),
      set_hash_(db, "UPDATE users SET password_hash = ?2 WHERE id = ?1"),
      remove_sessions_(db, "DELETE FROM sessions WHERE user_id = ?1"),
      remove_tokens_(db, "DELETE FROM api_tokens WHERE user_id = ?1"),
      remove_(db, "DELETE FROM users WHERE id = ?1") {}

std::optional<user_row> user_store::find(std::string_view name) {
  reset_on_exit r(find_);
  find_.bind(1, name);
  if (!find_.step()) return std::nullopt;
  return read_user(find_);
}

std::vector<user_row> user_store::all() {
  reset_on_exit r(all_);
  std::vector<user_row> out;
  while (all_.step()) out.push_back(read_user(all_));
  return out;
}

std::int64_t user_store::count() {
  reset_on_exit r(count_);
  return count_.step() ? count_.column_int64(0) : 0;
}

std::int64_t user_store::count_with_role(std::string_view role) {
  reset_on_exit r(count_role_);
  count_role_.bind(1, role);
  return count_role_.step() ? count_role_.column_int64(0) : 0;
}

std::optional<std::int64_t> user_store::insert(std::string_view name, std::string_view role,
                                               std::string_view password_hash, double created_t_s) {
  insert_.bind(1, name).bind(2, role).bind(3, password_hash).bind(4, created_t_s);
  insert_.run();
  if (db_.changes() == 0) return std::nullopt;
  return db_.last_insert_rowid();
}

bool user_store::set_password_hash(std::int64_t id, std::string_view password_hash) {
  set_hash_.bind(1, id).bind(2, password_hash);
  set_hash_.run();
  return db_.changes() > 0;
}

bool user_store::remove(std::int64_t id) {
  remove_sessions_.bind(1, id);
  remove_sessions_.run();
  remove_tokens_.bind(1, id);
  remove_tokens_.run();
  remove_.bind(1, id);
  remove_.run();
  return db_.changes() > 0;
}

}  // namespace insoled::db
