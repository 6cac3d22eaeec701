#include "db/session_store.hpp"

#include "db/connection.hpp"

namespace insoled::db {

session_store::session_store(connection& db)
    : db_(db),
      insert_(db,
              "INSERT INTO sessions (session_hash, user_id, csrf_token, created_t_s, last_seen_t_s) "
              "VALUES (?1, ?2, ?3, ?4, ?4)"),
      find_(db,
            "SELECT s.id, s.user_id, u.name, u.role, s.csrf_token, s.created_t_s, s.last_seen_t_s "
            "FROM sessions s JOIN users u ON u.id = s.user_id WHERE s.session_hash = ?1"),
      touch_(db, "UPDATE sessions SET last_seen_t_s = ?2 WHERE id = ?1"),
      remove_hash_(db, "DELETE FROM sessions WHERE session_hash = ?1"),
      remove_id_(db, "DELETE FROM sessions WHERE id = ?1"),
      remove_user_(db, "DELETE FROM sessions WHERE user_id = ?1"),
      remove_expired_(db, "DELETE FROM sessions WHERE last_seen_t_s < ?1 OR created_t_s < ?2") {}

void session_store::insert(std::span<const std::byte> session_hash, std::int64_t user_id, std::string_view csrf_token,
                           double now_s) {
  insert_.bind(1, session_hash).bind(2, user_id).bind(3, csrf_token).bind(4, now_s);
  insert_.run();
}

std::optional<session_row> session_store::find(std::span<const std::byte> session_hash) {
  reset_on_exit r(find_);
  find_.bind(1, session_hash);
  if (!find_.step()) return std::nullopt;
  return session_row{find_.column_int64(0), find_.column_int64(1),  find_.column_text(2),  find_.column_text(3),
                     find_.column_text(4),  find_.column_double(5), find_.column_double(6)};
}

void session_store::touch(std::int64_t id, double now_s) {
  touch_.bind(1, id).bind(2, now_s);
  touch_.run();
}

bool session_store::remove(std::span<const std::byte> session_hash) {
  remove_hash_.bind(1, session_hash);
  remove_hash_.run();
  return db_.changes() > 0;
}

bool session_store::remove(std::int64_t id) {
  remove_id_.bind(1, id);
  remove_id_.run();
  return db_.changes() > 0;
}

void session_store::remove_for_user(std::int64_t user_id) {
  remove_user_.bind(1, user_id);
  remove_user_.run();
}

std::int64_t session_store::remove_expired(double idle_before_s, double created_before_s) {
  remove_expired_.bind(1, idle_before_s).bind(2, created_before_s);
  remove_expired_.run();
  return db_.changes();
}

}  // namespace insoled::db
