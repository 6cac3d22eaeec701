#include "db/transaction.hpp"

#include <sqlite3.h>

#include "db/connection.hpp"

namespace insoled::db {

transaction::transaction(connection& db) : db_(db) { db_.exec("BEGIN IMMEDIATE"); }

transaction::~transaction() {
  if (done_) return;
  // After some errors (SQLITE_FULL, IOERR) SQLite has already rolled back: then this is a no-op.
  if (!sqlite3_get_autocommit(db_.handle())) sqlite3_exec(db_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

void transaction::commit() {
  db_.exec("COMMIT");
  done_ = true;
}

}  // namespace insoled::db
