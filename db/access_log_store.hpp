#pragma once
// The access log (table access_log, schema version 5): who read or exported which wearer's data,
// when and from where. Rows stay when their user is removed.
//
// Threading and lifetime: as the connection it is made on. Errors: sqlite_error.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "db/statement.hpp"

namespace insoled::db {

class connection;

struct access_row {
  std::int64_t id = 0;
  double t_s = 0;          // the first access of this row
  std::int64_t count = 1;  // identical accesses folded into this row
  std::int64_t user_id = 0;
  std::string user;
  std::optional<std::int64_t> token_id;  // empty: by a browser session
  std::string action;                    // what was done ("episodes", "export.csv", ...)
  std::string wearer_id;                 // empty when not about one wearer
  std::string remote_addr;
};

class access_log_store {
 public:
  // REQUIRES: `db` is migrated to schema version 5 or later.
  explicit access_log_store(connection& db);

  // Appends the rows (their ids are ignored); call inside a transaction to make it one write.
  void append(std::span<const access_row> rows);
  // Rows with from_s <= t_s < to_s, newest first (by time, then id), at most `limit`.
  std::vector<access_row> between(double from_s, double to_s, std::int64_t limit);

 private:
  statement insert_;
  statement between_;
};

}  // namespace insoled::db
