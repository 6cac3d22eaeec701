#pragma once
// The meta table (schema.hpp, version 4): facts about the database file that outlive a run.

#include <optional>
#include <string>

namespace insoled::db {

class connection;

// The wearer id kept in the file, if any. REQUIRES: schema version >= 4.
std::optional<std::string> stored_wearer_id(connection& db);

// The wearer id kept in the file; when there is none, a random one (16 lowercase hex digits from
// SQLite's randomblob) is stored first. Two processes racing get the same id. REQUIRES: a
// writable connection at schema version >= 4. Throws sqlite_error.
std::string ensure_wearer_id(connection& db);

}  // namespace insoled::db
