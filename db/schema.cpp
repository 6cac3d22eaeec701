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
    // 5: the clinicians' logins (server/auth/auth_service.hpp). Secrets are stored only as
    // BLAKE2b-256 hashes (32-byte BLOBs) of their text; passwords as crypto_pwhash_str strings.
    // The access log keeps the user's name and ids after the user is removed (no foreign key).
    R"sql(
CREATE TABLE users (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE,
  role TEXT NOT NULL CHECK (role IN ('clinician', 'admin')),
  password_hash TEXT NOT NULL,
  created_t_s REAL NOT NULL
);
CREATE TABLE api_tokens (
  id INTEGER PRIMARY KEY,
  user_id INTEGER NOT NULL REFERENCES users (id) ON DELETE CASCADE,
  token_hash BLOB NOT NULL UNIQUE,
  created_t_s REAL NOT NULL,
  expires_t_s REAL,
  revoked_t_s REAL
);
CREATE TABLE sessions (
  id INTEGER PRIMARY KEY,
  user_id INTEGER NOT NULL REFERENCES users (id) ON DELETE CASCADE,
  session_hash BLOB NOT NULL UNIQUE,
  csrf_token TEXT NOT NULL,
  created_t_s REAL NOT NULL,
  last_seen_t_s REAL NOT NULL
);
CREATE INDEX sessions_user ON sessions (user_id);
CREATE INDEX api_tokens_user ON api_tokens (user_id);
CREATE TABLE access_log (
  id INTEGER PRIMARY KEY,
  t_s REAL NOT NULL,
  count INTEGER NOT NULL,
  user_id INTEGER NOT NULL,
  user TEXT NOT NULL,
  token_id INTEGER,
  action TEXT NOT NULL,
  wearer_id TEXT NOT NULL,
  remote_addr TEXT NOT NULL
);
CREATE INDEX access_log_time ON access_log (t_s);
)sql",
    // 6: the uplink's outbox (db/outbox.hpp, docs/hub.md): while meta 'uplink' is 'on', every
    // episode, gap and daily summary written (inserted or replaced) is noted here by its key in
    // the same transaction, by trigger. One row per record: a record written again while its row
    // waits bumps the row's version, so that the sender, which deletes a row only at the version
    // it sent, never drops a newer write.
    R"sql(
CREATE TABLE outbox (
  id INTEGER PRIMARY KEY,
  kind INTEGER NOT NULL CHECK (kind IN (0, 1, 2)),
  item_key NOT NULL,
  version INTEGER NOT NULL DEFAULT 0,
  UNIQUE (kind, item_key)
);
CREATE TRIGGER outbox_episodes AFTER INSERT ON episodes
  WHEN EXISTS (SELECT 1 FROM meta WHERE key = 'uplink' AND value = 'on')
BEGIN
  INSERT INTO outbox (kind, item_key) VALUES (0, NEW.start_t_s)
    ON CONFLICT (kind, item_key) DO UPDATE SET version = version + 1;
END;
CREATE TRIGGER outbox_gaps AFTER INSERT ON gaps
  WHEN EXISTS (SELECT 1 FROM meta WHERE key = 'uplink' AND value = 'on')
BEGIN
  INSERT INTO outbox (kind, item_key) VALUES (1, NEW.start_t_s)
    ON CONFLICT (kind, item_key) DO UPDATE SET version = version + 1;
END;
CREATE TRIGGER outbox_daily_summaries AFTER INSERT ON daily_summaries
  WHEN EXISTS (SELECT 1 FROM meta WHERE key = 'uplink' AND value = 'on')
BEGIN
  INSERT INTO outbox (kind, item_key) VALUES (2, NEW.date)
    ON CONFLICT (kind, item_key) DO UPDATE SET version = version + 1;
END;
)sql",
    // 7: what the daemon's pipeline learnt about the wearer and the insole (db/learnt_state_store.hpp),
    // one row, tagged with the configuration's identity.
    R"sql(
CREATE TABLE learnt_state (
  id INTEGER PRIMARY KEY CHECK (id = 1),
  identity TEXT NOT NULL,
  saved_t_s REAL NOT NULL,
  standing_block_means BLOB NOT NULL,
  swing_zero_n BLOB
);
)sql",
    // 8: data quality: the sensors with a fault declared (core/signal/sensor_faults.hpp) during an
    // episode, bit k for sensor k (0: all sound; every older row is 0, from before detection); and
    // the detector's state kept across a restart (db/learnt_state_store.hpp), NULL when none saved.
    R"sql(
ALTER TABLE episodes ADD COLUMN faulty_sensors INTEGER NOT NULL DEFAULT 0;
ALTER TABLE in_progress ADD COLUMN faulty_sensors INTEGER NOT NULL DEFAULT 0;
ALTER TABLE learnt_state ADD COLUMN sensor_faults BLOB;
)sql",
};

}  // namespace

void migrate(connection& db, int target) {
  auto too_new = [&db](int have) {
    return std::runtime_error("database " + db.path() + " has schema version " + std::to_string(have) +
                              ", newer than this program's " + std::to_string(schema_version));
  };
  if (db.user_version() > schema_version) throw too_new(db.user_version());
  for (;;) {
    if (db.user_version() >= target) return;  // without a write lock when there is nothing to do
    transaction tx(db);
    const int have = db.user_version();  // again, under the lock
    if (have > schema_version) throw too_new(have);
    if (have >= target) return;
    db.exec(migrations[static_cast<std::size_t>(have)]);
    db.set_user_version(have + 1);
    tx.commit();
  }
}

}  // namespace insoled::db
