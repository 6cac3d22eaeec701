#include "db/schema.hpp"

#include <array>
#include <stdexcept>
#include <string>

#include "db/connection.hpp"
#include "db/transaction.hpp"

namespace insoled::db {

namespace {

// Times are REAL seconds since the Unix epoch (UTC); states are PROTOCOL.md section 6 codes.
constexpr std::array<const char*, schema_version> migrations = {
    // 1
    R"sql(
CREATE TABLE episodes (
  id INTEGER PRIMARY KEY,
  state INTEGER NOT NULL CHECK (state IN (0, 1, 2)),
  start_t_s REAL NOT NULL UNIQUE,
  end_t_s REAL NOT NULL CHECK (end_t_s >= start_t_s),
  steps INTEGER NOT NULL,
  classifier TEXT NOT NULL,
  mean_confidence REAL NOT NULL,
  gap_s REAL NOT NULL,
  cut_short INTEGER NOT NULL
);
CREATE TABLE gaps (
  id INTEGER PRIMARY KEY,
  start_t_s REAL NOT NULL UNIQUE,
  end_t_s REAL NOT NULL CHECK (end_t_s >= start_t_s)
);
CREATE TABLE in_progress (
  id INTEGER PRIMARY KEY CHECK (id = 1),
  state INTEGER NOT NULL,
  start_t_s REAL NOT NULL,
  end_t_s REAL NOT NULL,
  steps INTEGER NOT NULL,
  classifier TEXT NOT NULL,
  mean_confidence REAL NOT NULL,
  gap_s REAL NOT NULL
);
)sql",
    // 2
    R"sql(
CREATE TABLE daily_summaries (
  date TEXT PRIMARY KEY,
  tz TEXT NOT NULL,
  coverage_s REAL NOT NULL,
  valid INTEGER NOT NULL,
  walking_s REAL NOT NULL,
  standing_s REAL NOT NULL,
  off_feet_s REAL NOT NULL,
  walking_bouts INTEGER NOT NULL,
  bouts_lt10s INTEGER NOT NULL,
  bouts_10_30s INTEGER NOT NULL,
  bouts_30_60s INTEGER NOT NULL,
  bouts_ge60s INTEGER NOT NULL,
  bout_median_s REAL NOT NULL,
  bout_p90_s REAL NOT NULL,
  bout_longest_s REAL NOT NULL,
  steps INTEGER NOT NULL,
  cadence_spm REAL NOT NULL,
  sit_to_stand INTEGER NOT NULL,
  walking_min_by_hour BLOB NOT NULL
) WITHOUT ROWID;
CREATE TABLE raw_minutes (
  minute_t_s INTEGER PRIMARY KEY,
  samples INTEGER NOT NULL,
  data BLOB NOT NULL
);
)sql",
    // 3: raw_minutes holds the encoding of db/raw_minute_codec.hpp. One UTC minute may have
    // several rows (a restart or a clock step inside it), told apart by their first sample, so
    // that a row never replaces another. Rows of version 2 (whose format was undefined: nothing
    // wrote them) are kept, with first_t_s = minute_t_s.
    R"sql(
CREATE TABLE raw_minutes_v3 (
  minute_t_s INTEGER NOT NULL,
  first_t_s REAL NOT NULL,
  samples INTEGER NOT NULL,
  data BLOB NOT NULL,
  PRIMARY KEY (minute_t_s, first_t_s)
);
INSERT INTO raw_minutes_v3 (minute_t_s, first_t_s, samples, data)
  SELECT minute_t_s, minute_t_s, samples, data FROM raw_minutes;
DROP TABLE raw_minutes;
ALTER TABLE raw_minutes_v3 RENAME TO raw_minutes;
)sql",
    // 4: facts about the file that outlive a run, e.g. the wearer id made on first start.
    R"sql(
CREATE TABLE meta (
  key TEXT PRIMARY KEY,
  value TEXT NOT NULL
) WITHOUT ROWID;
)sql",
};

}  // namespace

void migrate(connection& db, int target) {
  const int have = db.user_version();
  if (have > schema_version)
    throw std::runtime_error("database " + db.path() + " has schema version " + std::to_string(have) +
                             ", newer than this program's " + std::to_string(schema_version));
  for (int v = have + 1; v <= target; ++v) {
    transaction tx(db);
    db.exec(migrations[static_cast<std::size_t>(v - 1)]);
    db.set_user_version(v);
    tx.commit();
  }
}

}  // namespace insoled::db
