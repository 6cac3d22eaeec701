#pragma once
// RAII transaction (STYLE habit 9, after SQLiteCpp's Transaction): BEGIN IMMEDIATE in the
// constructor, ROLLBACK in the destructor unless commit() succeeded. Destructors never throw.
// Lifetime: must not outlive its connection; no nesting.

namespace insoled::db {

class connection;

class transaction {
 public:
  // Throws sqlite_error (SQLITE_BUSY when another process holds the write lock too long).
  explicit transaction(connection& db);
  ~transaction();
  transaction(const transaction&) = delete;
  transaction& operator=(const transaction&) = delete;

  // Throws sqlite_error; on failure the destructor still rolls back.
  void commit();

 private:
  connection& db_;
  bool done_ = false;
};

}  // namespace insoled::db
