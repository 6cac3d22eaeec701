#pragma once
// One `insoled run` per database. Two daemons writing one file would each take the other's
// episode in progress for a crash's and close it (db::store_options::recover_in_progress), and
// both would store the same hours. So the daemon holds an exclusive flock(2) on "<database>.lock"
// for its whole life; the kernel drops it when the process ends, kill -9 and power loss included,
// so a crash never leaves a stale lock behind. The file holds the holder's pid, for the message.
//
// `insoled import` and the reading commands do not take it: they may run beside the daemon
// (SQLite's own locking keeps them safe, and import does not recover checkpoints).

#include <string>

namespace insoled::server {

class database_lock {
 public:
  // Takes the lock, or throws std::runtime_error with the one line to print: "storage.database
  // FILE is in use by another insoled run (pid N)". When the lock file cannot be created at all
  // (no such folder, no permission) nothing is locked and the database's own open reports why.
  explicit database_lock(const std::string& database_path);
  ~database_lock();  // releases it (the file stays: removing it would race with a new holder)
  database_lock(const database_lock&) = delete;
  database_lock& operator=(const database_lock&) = delete;

  static std::string lock_path_of(const std::string& database_path) { return database_path + ".lock"; }

 private:
  int fd_ = -1;
};

}  // namespace insoled::server
