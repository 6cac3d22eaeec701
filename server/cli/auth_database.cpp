#include "server/cli/auth_database.hpp"

#include <chrono>
#include <stdexcept>

namespace insoled::server::cli {

std::unique_ptr<auth::auth_service> open_auth_database(const config_flags& f) {
  const auto c = load(f);
  if (c.storage.database.empty())
    throw std::runtime_error("storage.database is empty (store nothing): there is no database to keep users in");
  return std::make_unique<auth::auth_service>(c.storage.database, c.http.auth);
}

double wall_now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace insoled::server::cli
