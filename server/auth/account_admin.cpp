#include "server/auth/account_admin.hpp"

#include <algorithm>

namespace insoled::server::auth {

std::optional<role> parse_role(std::string_view name) {
  if (name == "clinician") return role::clinician;
  if (name == "admin") return role::admin;
  return std::nullopt;
}

std::string_view role_name(role r) { return r == role::admin ? "admin" : "clinician"; }

bool valid_user_name(std::string_view n) {
  if (n.empty() || n.size() > 64) return false;
  auto lower_or_digit = [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9'); };
  if (!lower_or_digit(n.front())) return false;
  return std::all_of(n.begin(), n.end(), [&](char c) { return lower_or_digit(c) || c == '.' || c == '_' || c == '-'; });
}

void check_user_name(std::string_view name) {
  if (!valid_user_name(name))
    throw auth_error(auth_error::kind::invalid_name,
                     "user name '" + std::string(name.substr(0, 80)) +
                         "' is not 1-64 characters of a-z, 0-9, '.', '_', '-' starting with a letter or digit");
}

void check_password(std::string_view password) {
  if (password.size() < 8 || password.size() > 1024)
    throw auth_error(auth_error::kind::weak_password,
                     "a password has 8 to 1024 characters, this one has " + std::to_string(password.size()));
}

void check_expires_days(const std::optional<int>& days) {
  if (days && (*days < 1 || *days > 3650))
    throw auth_error(auth_error::kind::invalid_value,
                     "expires_days must be between 1 and 3650, got " + std::to_string(*days));
}

void throw_no_user(std::string_view name) {
  throw auth_error(auth_error::kind::not_found, "no user '" + std::string(name.substr(0, 80)) + "'");
}

void throw_last_admin(std::string_view name) {
  throw auth_error(auth_error::kind::last_admin,
                   "'" + std::string(name) + "' is the only admin; add another admin before removing it");
}

void throw_user_exists(std::string_view name) {
  throw auth_error(auth_error::kind::already_exists, "user '" + std::string(name) + "' exists already");
}

}  // namespace insoled::server::auth
