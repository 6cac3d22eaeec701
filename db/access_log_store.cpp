#include "db/access_log_store.hpp"

#include "db/connection.hpp"

namespace insoled::db {

access_log_store::access_log_store(connection& db)
    : insert_(db,
              "INSERT INTO access_log (t_s, count, user_id, user, token_id, action, wearer_id, remote_addr) "
              "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)"),
      between_(db,
               "SELECT id, t_s, count, user_id, user, token_id, action, wearer_id, remote_addr FROM access_log "
               "WHERE t_s >= ?1 AND t_s < ?2 ORDER BY t_s DESC, id DESC LIMIT ?3") {}

void access_log_store::append(std::span<const access_row> rows) {
  for (const auto& r : rows) {
    insert_.bind(1, r.t_s).bind(2, r.count).bind(3, r.user_id).bind(4, r.user);
    if (r.token_id)
      insert_.bind(5, *r.token_id);
    else
      insert_.bind_null(5);
    insert_.bind(6, r.action).bind(7, r.wearer_id).bind(8, r.remote_addr);
    insert_.run();
  }
}

std::vector<access_row> access_log_store::between(double from_s, double to_s, std::int64_t limit) {
  reset_on_exit r(between_);
  between_.bind(1, from_s).bind(2, to_s).bind(3, limit);
  std::vector<access_row> out;
  while (between_.step()) {
    access_row a;
    a.id = between_.column_int64(0);
    a.t_s = between_.column_double(1);
    a.count = between_.column_int64(2);
    a.user_id = between_.column_int64(3);
    a.user = between_.column_text(4);
    if (!between_.column_is_null(5)) a.token_id = between_.column_int64(5);
    a.action = between_.column_text(6);
    a.wearer_id = between_.column_text(7);
    a.remote_addr = between_.column_text(8);
    out.push_back(std::move(a));
  }
  return out;
}

}  // namespace insoled::db
