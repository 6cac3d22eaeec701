#include "db/connection.hpp"

#include <utility>

#include <sqlite3.h>

#include "db/sqlite_error.hpp"
#include "db/statement.hpp"

namespace insoled::db {

connection::connection(const std::string& path, open_mode mode, int busy_timeout_ms) : path_(path) {
  const int flags = (mode == open_mode::read_only ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE) |
                    SQLITE_OPEN_NOMUTEX | SQLITE_OPEN_URI;
  const int rc = sqlite3_open_v2(path.c_str(), &db_, flags, nullptr);
  if (rc != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close_v2(db_);
    db_ = nullptr;
    throw sqlite_error(rc, "open " + path + ": " + msg);
  }
  sqlite3_extended_result_codes(db_, 1);
  sqlite3_busy_timeout(db_, busy_timeout_ms);
}

connection::~connection() {
  if (db_) sqlite3_close_v2(db_);
}

connection::connection(connection&& o) noexcept : db_(std::exchange(o.db_, nullptr)), path_(std::move(o.path_)) {}

connection& connection::operator=(connection&& o) noexcept {
  if (this != &o) {
    if (db_) sqlite3_close_v2(db_);
    db_ = std::exchange(o.db_, nullptr);
    path_ = std::move(o.path_);
  }
  return *this;
}

void connection::check(int rc, const char* what) const {
  if (rc == SQLITE_OK || rc == SQLITE_ROW || rc == SQLITE_DONE) return;
  throw sqlite_error(rc, std::string(what) + " (" + path_ + "): " + sqlite3_errmsg(db_));
}

void connection::exec(const std::string& sql) {
  char* err = nullptr;
  const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err);
  if (rc != SQLITE_OK) {
    const std::string msg = err ? err : sqlite3_errstr(rc);
    sqlite3_free(err);
    throw sqlite_error(sqlite3_extended_errcode(db_), "exec (" + path_ + "): " + msg);
  }
}

std::string connection::pragma(const std::string& name) {
  statement st(*this, "PRAGMA " + name);
  return st.step() ? st.column_text(0) : std::string{};
}

int connection::user_version() { return std::stoi(pragma("user_version")); }

void connection::set_user_version(int v) { exec("PRAGMA user_version = " + std::to_string(v)); }

std::int64_t connection::last_insert_rowid() const { return sqlite3_last_insert_rowid(db_); }

std::int64_t connection::changes() const { return sqlite3_changes64(db_); }

bool connection::read_only() const { return sqlite3_db_readonly(db_, "main") == 1; }

void connection::set_busy_timeout(int busy_timeout_ms) { sqlite3_busy_timeout(db_, busy_timeout_ms); }

}  // namespace insoled::db
