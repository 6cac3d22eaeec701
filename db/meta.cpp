#include "db/meta.hpp"

#include "db/connection.hpp"
#include "db/statement.hpp"

namespace insoled::db {

std::optional<std::string> stored_wearer_id(connection& db) {
  statement st(db, "SELECT value FROM meta WHERE key = 'wearer_id'");
  if (!st.step()) return std::nullopt;
  return st.column_text(0);
}

std::string ensure_wearer_id(connection& db) {
  db.exec("INSERT OR IGNORE INTO meta (key, value) VALUES ('wearer_id', lower(hex(randomblob(8))))");
  return *stored_wearer_id(db);
}

}  // namespace insoled::db
