#pragma once
// The clinicians' browser sessions (table sessions, schema version 5), found by the hash of their
// id. Expiry rules belong to server/auth; this only stores and deletes rows.
//
// Threading and lifetime: as the connection it is made on. Errors: sqlite_error.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "db/statement.hpp"

namespace insoled::db {

class connection;

struct session_row {
  std::int64_t id = 0;
  std::int64_t user_id = 0;
  std::string user;  // the user's name and role, joined from users
  std::string role;
  std::string csrf_token;
  double created_t_s = 0;
  double last_seen_t_s = 0;
};

class session_store {
 public:
  // REQUIRES: `db` is migrated to schema version 5 or later.
  explicit session_store(connection& db);

  void insert(std::span<const std::byte> session_hash, std::int64_t user_id, std::string_view csrf_token, double now_s);
  // The session with this hash whose user still exists.
  std::optional<session_row> find(std::span<const std::byte> session_hash);
  void touch(std::int64_t id, double now_s);
  // False when there was no such session.
  bool remove(std::span<const std::byte> session_hash);
  bool remove(std::int64_t id);
  void remove_for_user(std::int64_t user_id);
  // Deletes sessions last seen before `idle_before_s` or created before `created_before_s`;
  // returns how many.
  std::int64_t remove_expired(double idle_before_s, double created_before_s);

 private:
  connection& db_;
  statement insert_;
  statement find_;
  statement touch_;
  statement remove_hash_;
  statement remove_id_;
  statement remove_user_;
  statement remove_expired_;
};

}  // namespace insoled::db
