# The clinicians' logins: users, sessions, API tokens, the failed-login limiter and the access
# log, over db/'s stores. libsodium lives here: Argon2id password hashes, random secrets, their
# BLAKE2b hashes and constant-time comparisons.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
insoled_library(insoled_auth server/auth
  SOURCES
    account_admin.cpp
    auth_service.cpp
    login_limiter.cpp
    password_hash.cpp
    secret.cpp
  DEPS insoled_config insoled_db
  PRIVATE_DEPS PkgConfig::SODIUM)
