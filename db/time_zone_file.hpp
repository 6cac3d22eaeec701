#pragma once
// Loads an IANA time zone from the system's compiled tz database (Debian package tzdata), the
// file-reading half of core/daily/tzif_parser.hpp. Lives outside core because core does no I/O.

#include <string>

#include "core/daily/time_zone.hpp"

namespace insoled::db {

inline constexpr const char* default_zoneinfo_dir = "/usr/share/zoneinfo";

// `name` as in "Europe/Berlin" or "UTC". Throws std::runtime_error with one clear line for a
// malformed name, a missing zone or an unreadable file.
core::time_zone load_time_zone(const std::string& name, const std::string& zoneinfo_dir = default_zoneinfo_dir);

}  // namespace insoled::db
