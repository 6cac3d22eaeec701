#pragma once
// The logins of the daemon's database, for `insoled user` and `insoled token`: the file is found
// as `insoled run` finds it (storage.database of --config and --set).

#include <memory>

#include "server/auth/auth_service.hpp"
#include "server/cli/config_flags.hpp"

namespace insoled::server::cli {

// Opens (creates, migrates) the configured database. Throws config::config_error for a bad
// configuration, std::runtime_error when storage.database is empty ("store nothing": no users),
// db::sqlite_error when the file cannot be opened.
std::unique_ptr<auth::auth_service> open_auth_database(const config_flags& f);

// Wall-clock seconds since the Unix epoch, for the database's times.
double wall_now_s();

}  // namespace insoled::server::cli
