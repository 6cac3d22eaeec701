#include "db/outbox.hpp"

#include "core/daily/civil_date.hpp"
#include "db/connection.hpp"
#include "db/episode_row.hpp"
#include "db/statement.hpp"
#include "db/summary_table.hpp"
#include "db/transaction.hpp"

namespace insoled::db {

std::int64_t set_uplink(connection& db, bool on) {
  transaction tx(db);
  statement get(db, "SELECT value FROM meta WHERE key = 'uplink'");
  const bool was_on = get.step() && get.column_text(0) == "on";
  std::int64_t queued = 0;
  if (on && !was_on) {
    db.exec(
        "INSERT INTO outbox (kind, item_key) SELECT 0, start_t_s FROM episodes WHERE true "
        "ON CONFLICT (kind, item_key) DO UPDATE SET version = version + 1");
    queued += db.changes();
    db.exec(
        "INSERT INTO outbox (kind, item_key) SELECT 1, start_t_s FROM gaps WHERE true "
        "ON CONFLICT (kind, item_key) DO UPDATE SET version = version + 1");
    queued += db.changes();
    db.exec(
        "INSERT INTO outbox (kind, item_key) SELECT 2, date FROM daily_summaries WHERE true "
        "ON CONFLICT (kind, item_key) DO UPDATE SET version = version + 1");
    queued += db.changes();
  }
  if (!on) db.exec("DELETE FROM outbox");
  statement put(db, "INSERT OR REPLACE INTO meta (key, value) VALUES ('uplink', ?1)");
  put.bind(1, std::string_view(on ? "on" : "off")).run();
  tx.commit();
  return queued;
}

std::vector<outbox_entry> read_outbox(connection& db, std::size_t limit) {
  statement rows(db, "SELECT id, version, kind, item_key FROM outbox ORDER BY id LIMIT ?1");
  statement episode(
      db, std::string("SELECT ") + detail::episode_columns + ", cut_short FROM episodes WHERE start_t_s = ?1");
  statement gap(db, "SELECT start_t_s, end_t_s FROM gaps WHERE start_t_s = ?1");
  rows.bind(1, static_cast<std::int64_t>(limit));
  std::vector<outbox_entry> out;
  while (rows.step()) {
    outbox_entry e;
    e.id = rows.column_int64(0);
    e.version = rows.column_int64(1);
    const auto kind = rows.column_int64(2);
    if (kind == 0) {
      reset_on_exit r(episode);
      episode.bind(1, rows.column_double(3));
      if (episode.step()) {
        auto ep = detail::read_episode(episode);
        ep.cut_short = episode.column_int64(detail::episode_column_count) != 0;
        e.item = std::move(ep);
      }
    } else if (kind == 1) {
      reset_on_exit r(gap);
      gap.bind(1, rows.column_double(3));
      if (gap.step()) e.item = core::gap{gap.column_double(0), gap.column_double(1)};
    } else if (const auto date = core::parse_civil_date(rows.column_text(3))) {
      auto days = get_summaries(db, *date, *date);
      if (!days.empty()) e.item = std::move(days.front());
    }
    out.push_back(std::move(e));
  }
  return out;
}

std::int64_t remove_outbox(connection& db, const std::vector<std::pair<std::int64_t, std::int64_t>>& rows) {
  transaction tx(db);
  statement del(db, "DELETE FROM outbox WHERE id = ?1 AND version = ?2");
  std::int64_t n = 0;
  for (const auto& [id, version] : rows) {
    del.bind(1, id).bind(2, version).run();
    n += db.changes();
  }
  tx.commit();
  return n;
}

std::int64_t outbox_size(connection& db) {
  statement st(db, "SELECT count(*) FROM outbox");
  st.step();
  return st.column_int64(0);
}

std::optional<core::episode> stored_in_progress(connection& db) {
  statement st(db, std::string("SELECT ") + detail::episode_columns + " FROM in_progress WHERE id = 1");
  if (!st.step()) return std::nullopt;
  return detail::read_episode(st);
}

}  // namespace insoled::db
