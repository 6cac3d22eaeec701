#pragma once
// Rows of the daily_summaries table (schema.hpp, version 2): columns named as the fields of
// core::daily_summary; walking_min_by_hour is a BLOB of 24 IEEE-754 doubles, little-endian.

#include <vector>

#include "core/daily/civil_date.hpp"
#include "core/daily/daily_summary.hpp"

namespace insoled::db {

class connection;

// Inserts or replaces the rows (by date). REQUIRES: inside a transaction for atomicity.
void put_summaries(connection& db, const std::vector<core::daily_summary>& days);
std::vector<core::daily_summary> get_summaries(connection& db, core::civil_date first, core::civil_date last);

}  // namespace insoled::db
