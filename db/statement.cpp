#include "db/statement.hpp"

#include <sqlite3.h>

#include "db/connection.hpp"

namespace insoled::db {

statement::statement(connection& db, std::string_view sql) : db_(db) {
  db_.check(sqlite3_prepare_v2(db.handle(), sql.data(), static_cast<int>(sql.size()), &st_, nullptr), "prepare");
}

statement::~statement() { sqlite3_finalize(st_); }

statement& statement::bind(int i, double v) {
  db_.check(sqlite3_bind_double(st_, i, v), "bind");
  return *this;
}

statement& statement::bind(int i, std::int64_t v) {
  db_.check(sqlite3_bind_int64(st_, i, v), "bind");
  return *this;
}

statement& statement::bind(int i, std::string_view v) {
  db_.check(sqlite3_bind_text(st_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT), "bind");
  return *this;
}

statement& statement::bind(int i, std::span<const std::byte> v) {
  db_.check(sqlite3_bind_blob(st_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT), "bind");
  return *this;
}

statement& statement::bind_null(int i) {
  db_.check(sqlite3_bind_null(st_, i), "bind");
  return *this;
}

bool statement::step() {
  const int rc = sqlite3_step(st_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  sqlite3_reset(st_);
  db_.check(rc, "step");
  return false;
}

void statement::run() {
  while (step()) {
  }
  reset();
}

void statement::reset() {
  sqlite3_reset(st_);
  sqlite3_clear_bindings(st_);
}

double statement::column_double(int c) const { return sqlite3_column_double(st_, c); }

std::int64_t statement::column_int64(int c) const { return sqlite3_column_int64(st_, c); }

std::string statement::column_text(int c) const {
  const auto* p = sqlite3_column_text(st_, c);
  return p ? std::string(reinterpret_cast<const char*>(p), static_cast<std::size_t>(sqlite3_column_bytes(st_, c)))
           : std::string{};
}

std::vector<std::byte> statement::column_blob(int c) const {
  const auto* p = static_cast<const std::byte*>(sqlite3_column_blob(st_, c));
  const auto n = static_cast<std::size_t>(sqlite3_column_bytes(st_, c));
  return p ? std::vector<std::byte>(p, p + n) : std::vector<std::byte>{};
}

bool statement::column_is_null(int c) const { return sqlite3_column_type(st_, c) == SQLITE_NULL; }

}  // namespace insoled::db
