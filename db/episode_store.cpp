#include "db/episode_store.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>

#include <sqlite3.h>

#include "core/daily/day_summarizer.hpp"
#include "db/episode_row.hpp"
#include "db/schema.hpp"
#include "db/sqlite_error.hpp"
#include "db/statement.hpp"
#include "db/summary_table.hpp"
#include "db/transaction.hpp"

namespace insoled::db {

namespace {

using detail::bind_episode;
using detail::episode_columns;
using detail::read_episode;

std::string sql(const char* head, const char* tail) { return std::string(head) + episode_columns + tail; }

// Whether a row of `table` overlaps [?1, ?2) by more than a microsecond. Stored rows do not
// overlap one another, so only those starting inside and the last one starting before can; both
// are found through the index on start_t_s.
std::string overlap_sql(const std::string& table) {
  return "SELECT 1 FROM " + table +
         " WHERE start_t_s >= ?1 AND start_t_s < ?2 - 1e-6 UNION ALL "
         "SELECT 1 FROM (SELECT end_t_s FROM " +
         table +
         " WHERE start_t_s < ?1 ORDER BY start_t_s DESC LIMIT 1) "
         "WHERE end_t_s > ?1 + 1e-6 LIMIT 1";
}

}  // namespace

struct episode_store::statements {
  explicit statements(connection& db)
      : insert_episode(db,
                       sql("INSERT OR REPLACE INTO episodes (", ", cut_short) VALUES (?1,?2,?3,?4,?5,?6,?7,?8,?9)")),
        clear_checkpoint(db, "DELETE FROM in_progress WHERE start_t_s <= ?1"),
        put_checkpoint(db, sql("INSERT OR REPLACE INTO in_progress (id, ",
                               ") "
                               "SELECT 1,?1,?2,?3,?4,?5,?6,?7,?8 WHERE NOT EXISTS "
                               "(SELECT 1 FROM episodes WHERE start_t_s >= ?2) AND NOT EXISTS "
                               "(SELECT 1 FROM (SELECT end_t_s FROM episodes WHERE start_t_s < ?2 "
                               "ORDER BY start_t_s DESC LIMIT 1) WHERE end_t_s > ?2 + 1e-6)")),
        episode_overlap(db, overlap_sql("episodes")),
        gap_overlap(db, overlap_sql("gaps")),
        insert_gap(db, "INSERT OR REPLACE INTO gaps (start_t_s, end_t_s) VALUES (?1, ?2)"),
        insert_raw(db,
                   "INSERT OR REPLACE INTO raw_minutes (minute_t_s, first_t_s, samples, data) "
                   "VALUES (?1, ?2, ?3, ?4)"),
        prune_raw(db,
                  "DELETE FROM raw_minutes WHERE rowid IN (SELECT rowid FROM raw_minutes "
                  "WHERE minute_t_s < ?1 ORDER BY minute_t_s LIMIT ?2)") {}
  statement insert_episode, clear_checkpoint, put_checkpoint, episode_overlap, gap_overlap, insert_gap, insert_raw,
      prune_raw;
};

episode_store::episode_store(const std::string& path, store_options options)
    : options_(options),
      db_(path, options.read_only ? connection::open_mode::read_only : connection::open_mode::read_write_create,
          options.busy_timeout_ms) {
  if (options_.read_only) {
    if (db_.user_version() != schema_version)
      throw sqlite_error(SQLITE_READONLY, "database " + path + " is at schema version " +
                                              std::to_string(db_.user_version()) + ", needs " +
                                              std::to_string(schema_version) + " (open it once for writing)");
    return;
  }
  db_.pragma("journal_mode = WAL");
  db_.exec(options_.synchronous_full ? "PRAGMA synchronous = FULL" : "PRAGMA synchronous = NORMAL");
  if (options_.max_size_bytes > 0) {
    const auto page = std::stoll(db_.pragma("page_size"));
    db_.pragma("max_page_count = " + std::to_string(std::max<long long>(1, options_.max_size_bytes / page)));
  }
  migrate(db_);
  st_ = std::make_unique<statements>(db_);
  if (options_.recover_in_progress) recover();
}

episode_store::~episode_store() = default;

void episode_store::recover() {
  auto open = in_progress();
  if (!open) return;
  open->cut_short = true;
  transaction tx(db_);
  bind_episode(st_->insert_episode, *open);
  st_->insert_episode.bind(9, 1).step();
  st_->insert_episode.reset();
  db_.exec("DELETE FROM in_progress");
  tx.commit();
  recovered_ = std::move(open);
}

std::int64_t episode_store::prune_raw_minutes(double newest_t_s) {
  st_->prune_raw.bind(1, static_cast<std::int64_t>(std::floor(newest_t_s - options_.raw_retention_s)))
      .bind(2, options_.raw_prune_rows);
  st_->prune_raw.run();
  return db_.changes();
}

bool episode_store::covered(statement& overlap, double t0_s, double t1_s) {
  overlap.bind(1, t0_s).bind(2, std::max(t1_s, t0_s + 2e-6));
  const bool found = overlap.step();
  overlap.reset();
  return found;
}

bool episode_store::covered(double t0_s, double t1_s) { return covered(st_->episode_overlap, t0_s, t1_s); }

write_outcome episode_store::write(std::span<const store_item> items) {
  write_outcome out;
  if (!st_) throw sqlite_error(SQLITE_READONLY, "episode store " + db_.path() + " is read-only");
  std::optional<double> newest_t_s;
  auto saw = [&](double t_s) { newest_t_s = std::max(newest_t_s.value_or(t_s), t_s); };
  transaction tx(db_);
  for (const auto& item : items) {
    std::visit(
        [&](const auto& x) {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, checkpoint>)
            saw(x.open.end_t_s);
          else if constexpr (std::is_same_v<T, raw_minute>)
            saw(x.first_t_s);
          else
            saw(x.end_t_s);
        },
        item);
    if (const auto* e = std::get_if<core::episode>(&item)) {
      if (covered(st_->episode_overlap, e->start_t_s, e->end_t_s)) {
        if (out.refused_episodes++ == 0) out.first_refused = *e;
        continue;
      }
      bind_episode(st_->insert_episode, *e);
      st_->insert_episode.bind(9, e->cut_short ? 1 : 0);
      st_->insert_episode.run();
      st_->clear_checkpoint.bind(1, e->start_t_s + 1e-6);
      st_->clear_checkpoint.run();
    } else if (const auto* g = std::get_if<core::gap>(&item)) {
      if (covered(st_->gap_overlap, g->start_t_s, g->end_t_s)) {
        ++out.refused_gaps;
        continue;
      }
      st_->insert_gap.bind(1, g->start_t_s).bind(2, g->end_t_s);
      st_->insert_gap.run();
    } else if (const auto* c = std::get_if<checkpoint>(&item)) {
      bind_episode(st_->put_checkpoint, c->open);
      st_->put_checkpoint.run();
    } else if (const auto* r = std::get_if<raw_minute>(&item)) {
      st_->insert_raw.bind(1, r->minute_t_s)
          .bind(2, r->first_t_s)
          .bind(3, r->samples)
          .bind(4, std::span<const std::byte>(r->data));
      st_->insert_raw.run();
    }
  }
  const bool prune = newest_t_s && *newest_t_s >= next_prune_t_s_;
  const std::int64_t pruned = prune ? prune_raw_minutes(*newest_t_s) : 0;
  tx.commit();
  if (prune) next_prune_t_s_ = pruned >= options_.raw_prune_rows ? -1e300 : *newest_t_s + options_.raw_prune_interval_s;
  return out;
}

std::vector<core::episode> episode_store::episodes_between(double t0, double t1) {
  statement st(db_, sql("SELECT ",
                        ", cut_short FROM episodes WHERE start_t_s < ?2 AND start_t_s >= "
                        "coalesce((SELECT max(start_t_s) FROM episodes WHERE start_t_s <= ?1), ?1) "
                        "ORDER BY start_t_s"));
  st.bind(1, t0).bind(2, t1);
  std::vector<core::episode> out;
  while (st.step()) {
    out.push_back(read_episode(st));
    out.back().cut_short = st.column_int64(detail::episode_column_count) != 0;
  }
  return out;
}

std::vector<core::gap> episode_store::gaps_between(double t0, double t1) {
  statement st(db_,
               "SELECT start_t_s, end_t_s FROM gaps WHERE start_t_s < ?2 AND start_t_s >= "
               "coalesce((SELECT max(start_t_s) FROM gaps WHERE start_t_s <= ?1), ?1) ORDER BY start_t_s");
  st.bind(1, t0).bind(2, t1);
  std::vector<core::gap> out;
  while (st.step()) out.push_back({st.column_double(0), st.column_double(1)});
  return out;
}

std::optional<core::episode> episode_store::in_progress() {
  statement st(db_, sql("SELECT ", " FROM in_progress WHERE id = 1"));
  if (!st.step()) return std::nullopt;
  auto e = read_episode(st);
  e.cut_short = true;
  return e;
}

std::vector<raw_minute> episode_store::raw_minutes_between(std::int64_t t0, std::int64_t t1) {
  statement st(db_,
               "SELECT minute_t_s, first_t_s, samples, data FROM raw_minutes WHERE minute_t_s >= ?1 AND "
               "minute_t_s < ?2 ORDER BY minute_t_s, first_t_s");
  st.bind(1, t0).bind(2, t1);
  std::vector<raw_minute> out;
  while (st.step())
    out.push_back(
        {st.column_int64(0), st.column_double(1), static_cast<std::int32_t>(st.column_int64(2)), st.column_blob(3)});
  return out;
}

std::vector<raw_sample> episode_store::raw_samples_between(double t0, double t1) {
  std::vector<raw_sample> out;
  const auto first_minute = static_cast<std::int64_t>(std::floor(t0 / 60)) * 60;
  const auto end_minute = static_cast<std::int64_t>(std::floor(t1 / 60)) * 60 + 60;
  for (const auto& row : raw_minutes_between(first_minute, end_minute)) {
    const auto samples = decode_raw_minute(row.data);
    if (!samples || samples->size() != static_cast<std::size_t>(row.samples))
      throw std::runtime_error("raw minute " + std::to_string(row.minute_t_s) + " (first sample at " +
                               std::to_string(row.first_t_s) + " s) in " + db_.path() + " is not well formed");
    for (const auto& s : *samples)
      if (s.t_s >= t0 && s.t_s < t1) out.push_back(s);
  }
  return out;
}

std::vector<core::daily_summary> episode_store::recompute_summaries(const core::time_zone& tz, core::civil_date first,
                                                                    core::civil_date last,
                                                                    const core::summary_rules& rules) {
  const double t0 = tz.day_start_t_s(first), t1 = tz.day_start_t_s(core::next_day(last));
  const auto eps = episodes_between(t0, t1);
  const auto gaps = gaps_between(t0, t1);
  auto days = core::summarize_days(tz, first, last, eps, gaps, rules);
  transaction tx(db_);
  put_summaries(db_, days);
  tx.commit();
  return days;
}

std::vector<core::daily_summary> episode_store::summaries_between(core::civil_date first, core::civil_date last) {
  return get_summaries(db_, first, last);
}

}  // namespace insoled::db
