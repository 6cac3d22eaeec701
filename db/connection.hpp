#pragma once
// RAII owner of one SQLite connection (STYLE habit 9).
//
// Threading: a connection and its statements are used by one thread at a time (the library is
// built serialized, but we never share a connection on purpose). Lifetime: statements and
// transactions made from it must not outlive it.

#include <cstdint>
#include <string>

struct sqlite3;

namespace insoled::db {

class connection {
 public:
  enum class open_mode { read_write_create, read_only };

  // Opens (creates) the database at `path` (":memory:" for a private in-memory database), with
  // extended result codes and the given busy timeout. Throws sqlite_error.
  explicit connection(const std::string& path, open_mode mode = open_mode::read_write_create,
                      int busy_timeout_ms = 1000);
  ~connection();  // closes; never throws
  connection(connection&& other) noexcept;
  connection& operator=(connection&& other) noexcept;
  connection(const connection&) = delete;
  connection& operator=(const connection&) = delete;

  // Runs one or more statements without results. Throws sqlite_error.
  void exec(const std::string& sql);
  // The value of a PRAGMA that returns one value, as text ("wal", "ok", "3").
  std::string pragma(const std::string& name);

  int user_version();
  void set_user_version(int v);
  std::int64_t last_insert_rowid() const;
  // Rows changed by the last INSERT, UPDATE or DELETE.
  std::int64_t changes() const;
  bool read_only() const;
  // How long a statement waits for another connection's lock before SQLITE_BUSY (0: not at all).
  void set_busy_timeout(int busy_timeout_ms);

  sqlite3* handle() const { return db_; }
  const std::string& path() const { return path_; }

  // Throws sqlite_error for rc unless it is SQLITE_OK / ROW / DONE; `what` prefixes the message.
  void check(int rc, const char* what) const;

 private:
  sqlite3* db_ = nullptr;
  std::string path_;
};

}  // namespace insoled::db
