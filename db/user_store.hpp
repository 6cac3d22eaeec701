#pragma once
// The clinicians' accounts (table users, schema version 5). Rows only: names, roles and password
// hashes are checked by server/auth, which owns the rules.
//
// Threading and lifetime: as the connection it is made on (one thread at a time; must not outlive
// it). Errors: sqlite_error.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "db/statement.hpp"

namespace insoled::db {

class connection;

struct user_row {
  std::int64_t id = 0;
  std::string name;
  std::string role;           // "clinician" or "admin" (the table's CHECK)
  std::string password_hash;  // crypto_pwhash_str's text
  double created_t_s = 0;
};

class user_store {
 public:
  // REQUIRES: `db` is migrated to schema version 5 or later.
  explicit user_store(connection& db);

  std::optional<user_row> find(std::string_view name);
  std::vector<user_row> all();  // by id
  std::int64_t count();
  std::int64_t count_with_role(std::string_view role);

  // The new row's id, or nullopt when the name is taken.
  std::optional<std::int64_t> insert(std::string_view name, std::string_view role, std::string_view password_hash,
                                     double created_t_s);
  // False when there is no such user.
  bool set_password_hash(std::int64_t id, std::string_view password_hash);
  // Deletes the user with its sessions and API tokens (call inside a transaction to make it one
  // step). False when there is no such user.
  bool remove(std::int64_t id);

 private:
  connection& db_;
  statement find_;
  statement all_;
  statement count_;
  statement count_role_;
  statement insert_;
  statement set_hash_;
  statement remove_sessions_;
  statement remove_tokens_;
  statement remove_;
};

}  // namespace insoled::db
