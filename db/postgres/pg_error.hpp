#pragma once
// A PostgreSQL failure: the server's message and its SQLSTATE (five characters, "" when the
// connection itself failed: refused, reset, timed out).

#include <stdexcept>
#include <string>

namespace insoled::db::pg {

class pg_error : public std::runtime_error {
 public:
  pg_error(const std::string& what, std::string sqlstate) : std::runtime_error(what), sqlstate_(std::move(sqlstate)) {}
  const std::string& sqlstate() const { return sqlstate_; }
  // Class 08 (connection exception), 57P0x (admin shutdown, crash shutdown, cannot connect now)
  // or no SQLSTATE at all: the server went away; a new connection may succeed.
  bool connection_lost() const {
    return sqlstate_.empty() || sqlstate_.starts_with("08") || sqlstate_.starts_with("57P");
  }
  // 40001 serialization failure, 40P01 deadlock: the transaction may simply be retried.
  bool retryable() const { return connection_lost() || sqlstate_ == "40001" || sqlstate_ == "40P01"; }

 private:
  std::string sqlstate_;
};

}  // namespace insoled::db::pg
