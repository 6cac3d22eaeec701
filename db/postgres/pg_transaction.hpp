#pragma once
// BEGIN on construction, ROLLBACK at scope exit unless commit() ran (STYLE habit 9).
// Errors: pg_error from BEGIN and COMMIT; the destructor never throws.

#include "db/postgres/pg_connection.hpp"

namespace insoled::db::pg {

class transaction {
 public:
  explicit transaction(connection& c) : c_(c) { c_.exec("BEGIN"); }
  ~transaction() {
    if (open_) try {
        c_.exec("ROLLBACK");
      } catch (...) {  // a lost connection rolls back by itself
      }
  }
  transaction(const transaction&) = delete;
  transaction& operator=(const transaction&) = delete;
  void commit() {
    open_ = false;
    c_.exec("COMMIT");
  }

 private:
  connection& c_;
  bool open_ = true;
};

}  // namespace insoled::db::pg
