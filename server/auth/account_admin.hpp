#pragma once
// User administration as the admin routes (/users, /tokens, /audit: server/http/admin_routes.hpp)
// see it, over whichever store holds the accounts: the home's SQLite (auth_service.hpp) or the
// clinic hub's PostgreSQL (server/hub/pg_account_admin.hpp). One set of rules for both: user
// names, password lengths, token lifetimes, the last admin (check_user_name, check_password,
// check_expires_days below).
//
// Errors: every operation throws auth_error for what the caller got wrong (the HTTP layer maps
// `kind` to 400, 404 or 409); a failing database propagates its own error (503/500).
// Threading: implementations are thread-safe. add_user and set_password block for one Argon2id
// hash: call them off the I/O threads.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "db/access_log_store.hpp"

namespace insoled::server::auth {

enum class role { clinician, admin };

// "clinician" or "admin"; anything else (other case included) gives nullopt.
std::optional<role> parse_role(std::string_view name);
std::string_view role_name(role r);

struct user_info {
  std::int64_t id = 0;
  std::string name;
  role r = role::clinician;
  double created_t_s = 0;
};

struct token_info {
  std::int64_t id = 0;
  std::string user;
  double created_t_s = 0;
  std::optional<double> expires_t_s;  // empty: never expires
  std::optional<double> revoked_t_s;  // set once revoked
};

// A new API token: `token` is shown once (only its hash is kept).
struct created_token {
  std::int64_t id = 0;
  std::string token;
  std::optional<double> expires_t_s;
};

// One row of the access log: t_s, count (identical accesses of one batch folded), user_id, user,
// token_id, action, wearer_id, remote_addr (db/access_log_store.hpp).
using access_entry = db::access_row;

// An admin operation refused; `what()` is one line for a person, `kind` is for an HTTP status.
class auth_error : public std::runtime_error {
 public:
  enum class kind {
    invalid_name,    // 400: user names are 1-64 of [a-z0-9._-], starting with a letter or digit
    weak_password,   // 400: passwords are 8-1024 bytes
    invalid_value,   // 400: e.g. expires_days out of 1..3650
    not_found,       // 404: no such user / token
    already_exists,  // 409: the user name is taken
    last_admin,      // 409: removing this user would leave no admin
  };
  auth_error(kind k, const std::string& what) : std::runtime_error(what), kind_(k) {}
  kind code() const { return kind_; }

 private:
  kind kind_;
};

// The rules, each throwing auth_error of its kind.
bool valid_user_name(std::string_view name);
void check_user_name(std::string_view name);                 // invalid_name
void check_password(std::string_view password);              // weak_password
void check_expires_days(const std::optional<int>& days);     // invalid_value: 1..3650 or none
[[noreturn]] void throw_no_user(std::string_view name);      // not_found
[[noreturn]] void throw_last_admin(std::string_view name);   // last_admin
[[noreturn]] void throw_user_exists(std::string_view name);  // already_exists

class account_admin {
 public:
  virtual ~account_admin() = default;
  virtual std::vector<user_info> users() = 0;  // by id
  // Throws auth_error (invalid_name, weak_password, already_exists). Blocking (one hash).
  virtual user_info add_user(std::string_view name, role r, std::string_view password, double now_s) = 0;
  // Removes the user, its sessions and its tokens (the access log keeps the name). Throws
  // auth_error (not_found, last_admin).
  virtual void remove_user(std::string_view name) = 0;
  // Sets the password and ends the user's sessions. Throws auth_error (not_found, weak_password).
  virtual void set_password(std::string_view name, std::string_view password) = 0;
  // `expires_days` empty: never expires. Throws auth_error (not_found, invalid_value).
  virtual created_token create_token(std::string_view user, std::optional<int> expires_days, double now_s) = 0;
  virtual std::vector<token_info> tokens() = 0;  // every token, revoked and expired ones included, by id
  // Revokes the token at once (its row stays, for the list). Throws auth_error (not_found).
  virtual void revoke_token(std::int64_t id, double now_s) = 0;
  // Rows with from_s <= t_s < to_s, newest first, at most `limit` (1..10000), what is buffered
  // included.
  virtual std::vector<access_entry> access_log(double from_s, double to_s, int limit) = 0;
};

}  // namespace insoled::server::auth
