#pragma once
// Rows of the daily_summaries table (schema.hpp, version 2): columns named as the fields of
// core::daily_summary; walking_min_by_hour is a BLOB of 24 IEEE-754 doubles, little-endian.

#include <vector>

#include "core/daily/civil_date.hpp"
#include "core/daily/daily_summary.hpp"
#include "db/statement.hpp"

namespace insoled::db {

class connection;

// Inserts or replaces the rows (by date). REQUIRES: inside a transaction for atomicity.
void put_summaries(connection& db, const std::vector<core::daily_summary>& days);
// The stored summaries of days first..last, by date (prepares its query for this one call).
std::vector<core::daily_summary> get_summaries(connection& db, core::civil_date first, core::civil_date last);

// get_summaries' query prepared once, for a reader that asks again and again (store_reader: the
// dashboard's every request): SQLite compiles the SELECT once, not once per call.
// Threading and lifetime: as the connection; must not outlive it. Errors: sqlite_error (the
// statement is reset all the same, ready for the next call).
class summary_query {
 public:
  explicit summary_query(connection& db);
  std::vector<core::daily_summary> run(core::civil_date first, core::civil_date last);

 private:
  statement st_;
};

}  // namespace insoled::db
