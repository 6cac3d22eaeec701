#pragma once
// The one exception type of db/: an SQLite failure with its (extended) result code.

#include <stdexcept>
#include <string>

namespace insoled::db {

class sqlite_error : public std::runtime_error {
 public:
  sqlite_error(int code, const std::string& what) : std::runtime_error(what), code_(code) {}
  // Extended result code (SQLITE_BUSY, SQLITE_FULL, SQLITE_READONLY, ...; primary = code & 0xff).
  int code() const { return code_; }

 private:
  int code_;
};

}  // namespace insoled::db
