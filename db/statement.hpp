#pragma once
// RAII prepared statement (STYLE habit 9). Binding indices and columns are 1-based and 0-based
// as in SQLite. Lifetime: must not outlive its connection. Not thread-safe.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

struct sqlite3_stmt;

namespace insoled::db {

class connection;

class statement {
 public:
  // Throws sqlite_error when the SQL does not compile.
  statement(connection& db, std::string_view sql);
  ~statement();  // finalizes; never throws
  statement(const statement&) = delete;
  statement& operator=(const statement&) = delete;

  statement& bind(int index, double v);
  statement& bind(int index, std::int64_t v);
  statement& bind(int index, int v) { return bind(index, static_cast<std::int64_t>(v)); }
  statement& bind(int index, std::string_view v);            // copied
  statement& bind(int index, std::span<const std::byte> v);  // copied, as a BLOB
  statement& bind_null(int index);

  // Steps once: true when a row is ready, false when done. Throws sqlite_error.
  bool step();
  // Runs to completion (for statements without rows), then resets.
  void run();
  // Ready for new bindings and another run.
  void reset();

  double column_double(int col) const;
  std::int64_t column_int64(int col) const;
  std::string column_text(int col) const;
  std::vector<std::byte> column_blob(int col) const;
  bool column_is_null(int col) const;

 private:
  connection& db_;
  sqlite3_stmt* st_ = nullptr;
};

// Resets a statement kept for reuse when the scope ends, so that it is ready for its next use
// even when reading a row threw. Lifetime: must not outlive the statement.
class reset_on_exit {
 public:
  explicit reset_on_exit(statement& st) : st_(st) {}
  ~reset_on_exit() { st_.reset(); }
  reset_on_exit(const reset_on_exit&) = delete;
  reset_on_exit& operator=(const reset_on_exit&) = delete;

 private:
  statement& st_;
};

}  // namespace insoled::db
