#pragma once
// The API tokens for scripts (table api_tokens, schema version 5), found by the hash of their
// text. A revoked token keeps its row (for the list) with its revocation time.
//
// Threading and lifetime: as the connection it is made on. Errors: sqlite_error.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "db/statement.hpp"

namespace insoled::db {

class connection;

struct token_row {
  std::int64_t id = 0;
  std::int64_t user_id = 0;
  std::string user;  // the user's name and role, joined from users
  std::string role;
  double created_t_s = 0;
  std::optional<double> expires_t_s;
  std::optional<double> revoked_t_s;
};

class token_store {
 public:
  // REQUIRES: `db` is migrated to schema version 5 or later.
  explicit token_store(connection& db);

  // The new token's id.
  std::int64_t insert(std::span<const std::byte> token_hash, std::int64_t user_id, double created_t_s,
                      std::optional<double> expires_t_s);
  // The token with this hash whose user still exists (revoked or expired ones included).
  std::optional<token_row> find(std::span<const std::byte> token_hash);
  std::vector<token_row> all();  // by id
  // Sets the revocation time unless already revoked. False when there is no such token.
  bool revoke(std::int64_t id, double now_s);

 private:
  connection& db_;
  statement insert_;
  statement find_;
  statement all_;
  statement exists_;
  statement revoke_;
};

}  // namespace insoled::db
