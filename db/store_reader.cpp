#include "db/store_reader.hpp"

#include <sqlite3.h>

#include "db/episode_row.hpp"
#include "db/meta.hpp"
#include "db/sqlite_error.hpp"
#include "db/statement.hpp"
#include "db/summary_table.hpp"

namespace insoled::db {

store_reader::store_reader(const std::string& path) : db_(path, connection::open_mode::read_only) {
  const int v = db_.user_version();
  if (v < 3)
    throw sqlite_error(SQLITE_CANTOPEN, "database " + path + " is at schema version " + std::to_string(v) +
                                            " (not an insoled database yet)");
}

std::vector<core::daily_summary> store_reader::summaries(core::civil_date first, core::civil_date last) {
  if (!summaries_) summaries_.emplace(db_);
  return summaries_->run(first, last);
}

std::vector<core::episode> store_reader::episodes(const episode_page_query& q) {
  statement st(db_, std::string("SELECT ") + detail::episode_columns +
                        ", cut_short FROM episodes WHERE start_t_s < ?2 AND end_t_s > ?1 "
                        "AND (?3 < 0 OR state = ?3) AND start_t_s < ?4 ORDER BY start_t_s DESC LIMIT ?5");
  st.bind(1, q.from_t_s)
      .bind(2, q.to_t_s)
      .bind(3, q.state ? static_cast<int>(*q.state) : -1)
      .bind(4, q.before_start_t_s.value_or(1e300))
      .bind(5, static_cast<std::int64_t>(q.limit));
  std::vector<core::episode> out;
  while (st.step()) {
    out.push_back(detail::read_episode(st));
    out.back().cut_short = st.column_int64(detail::episode_column_count) != 0;
  }
  return out;
}

std::optional<core::episode> store_reader::in_progress() {
  statement st(db_, std::string("SELECT ") + detail::episode_columns + " FROM in_progress WHERE id = 1");
  if (!st.step()) return std::nullopt;
  return detail::read_episode(st);
}

std::vector<core::gap> store_reader::gaps(double from_t_s, double to_t_s) {
  statement st(db_, "SELECT start_t_s, end_t_s FROM gaps WHERE start_t_s < ?2 AND end_t_s > ?1 ORDER BY start_t_s");
  st.bind(1, from_t_s).bind(2, to_t_s);
  std::vector<core::gap> out;
  while (st.step()) out.push_back({st.column_double(0), st.column_double(1)});
  return out;
}

std::optional<std::string> store_reader::wearer_id() {
  if (db_.user_version() < 4) return std::nullopt;
  return stored_wearer_id(db_);
}

std::optional<double> store_reader::last_stored_t_s() {
  statement st(db_,
               "SELECT max(coalesce((SELECT max(end_t_s) FROM episodes), -1e300), "
               "coalesce((SELECT max(end_t_s) FROM in_progress), -1e300))");
  if (!st.step() || st.column_double(0) < -1e299) return std::nullopt;
  return st.column_double(0);
}

}  // namespace insoled::db
