#include "db/postgres/hub_schema.hpp"

#include <array>
#include <stdexcept>
#include <string>

#include "db/postgres/pg_transaction.hpp"

namespace insoled::db::pg {

namespace {

// Times are double precision seconds since the Unix epoch (UTC), exactly as the home's SQLite
// REAL columns, so that the hub's copy compares equal to the home's; states are PROTOCOL.md
// section 6 codes. Every row of a wearer's record is keyed by (wearer_id, its own key at home):
// the upserts of ingest overwrite (a correction) and never duplicate (a retry).
constexpr std::array<const char*, hub_schema_version> migrations = {
    // 1
    R"sql(
CREATE TABLE wearers (
  id text PRIMARY KEY CHECK (id ~ '^[A-Za-z0-9._-]{1,64}$'),
  name text NOT NULL,
  group_name text NOT NULL CHECK (group_name IN ('healthy', 'patient')),
  tz text NOT NULL,
  height_m double precision NOT NULL CHECK (height_m > 0 AND height_m < 3),
  device text NOT NULL DEFAULT '',
  created_t_s double precision NOT NULL
);
CREATE TABLE episodes (
  wearer_id text NOT NULL REFERENCES wearers (id) ON DELETE CASCADE,
  start_t_s double precision NOT NULL,
  end_t_s double precision NOT NULL CHECK (end_t_s >= start_t_s),
  state smallint NOT NULL CHECK (state IN (0, 1, 2)),
  steps bigint NOT NULL,
  classifier text NOT NULL,
  mean_confidence double precision NOT NULL,
  gap_s double precision NOT NULL,
  cut_short boolean NOT NULL,
  PRIMARY KEY (wearer_id, start_t_s)
);
CREATE TABLE gaps (
  wearer_id text NOT NULL REFERENCES wearers (id) ON DELETE CASCADE,
  start_t_s double precision NOT NULL,
  end_t_s double precision NOT NULL CHECK (end_t_s >= start_t_s),
  PRIMARY KEY (wearer_id, start_t_s)
);
CREATE TABLE daily_summaries (
  wearer_id text NOT NULL REFERENCES wearers (id) ON DELETE CASCADE,
  date date NOT NULL,
  tz text NOT NULL,
  coverage_s double precision NOT NULL,
  valid boolean NOT NULL,
  walking_s double precision NOT NULL,
  standing_s double precision NOT NULL,
  off_feet_s double precision NOT NULL,
  walking_bouts bigint NOT NULL,
  bouts_lt10s bigint NOT NULL,
  bouts_10_30s bigint NOT NULL,
  bouts_30_60s bigint NOT NULL,
  bouts_ge60s bigint NOT NULL,
  bout_median_s double precision NOT NULL,
  bout_p90_s double precision NOT NULL,
  bout_longest_s double precision NOT NULL,
  steps bigint NOT NULL,
  cadence_spm double precision NOT NULL,
  sit_to_stand bigint NOT NULL,
  walking_min_by_hour double precision[] NOT NULL CHECK (cardinality(walking_min_by_hour) = 24),
  PRIMARY KEY (wearer_id, date)
);
CREATE TABLE in_progress (
  wearer_id text PRIMARY KEY REFERENCES wearers (id) ON DELETE CASCADE,
  state smallint NOT NULL CHECK (state IN (0, 1, 2)),
  start_t_s double precision NOT NULL,
  end_t_s double precision NOT NULL,
  steps bigint NOT NULL,
  classifier text NOT NULL,
  mean_confidence double precision NOT NULL,
  gap_s double precision NOT NULL
);
CREATE TABLE wearer_status (
  wearer_id text PRIMARY KEY REFERENCES wearers (id) ON DELETE CASCADE,
  received_t_s double precision NOT NULL,
  sent_t_s double precision NOT NULL,
  link text NOT NULL,
  state text,
  last_sample_t_s double precision,
  status jsonb NOT NULL
);
CREATE TABLE users (
  id bigserial PRIMARY KEY,
  name text NOT NULL UNIQUE,
  role text NOT NULL CHECK (role IN ('clinician', 'admin')),
  password_hash text NOT NULL,
  created_t_s double precision NOT NULL
);
CREATE TABLE sessions (
  id bigserial PRIMARY KEY,
  user_id bigint NOT NULL REFERENCES users (id) ON DELETE CASCADE,
  session_hash bytea NOT NULL UNIQUE,
  csrf_token text NOT NULL,
  created_t_s double precision NOT NULL,
  last_seen_t_s double precision NOT NULL
);
CREATE INDEX sessions_user ON sessions (user_id);
CREATE TABLE api_tokens (
  id bigserial PRIMARY KEY,
  user_id bigint NOT NULL REFERENCES users (id) ON DELETE CASCADE,
  token_hash bytea NOT NULL UNIQUE,
  created_t_s double precision NOT NULL,
  expires_t_s double precision,
  revoked_t_s double precision
);
CREATE INDEX api_tokens_user ON api_tokens (user_id);
-- A home's token: it may write its own wearer's record and nothing else. One live token per
-- wearer (a new one is made after revoking the old).
CREATE TABLE device_tokens (
  id bigserial PRIMARY KEY,
  wearer_id text NOT NULL REFERENCES wearers (id) ON DELETE CASCADE,
  token_hash bytea NOT NULL UNIQUE,
  created_t_s double precision NOT NULL,
  revoked_t_s double precision
);
CREATE UNIQUE INDEX device_tokens_live ON device_tokens (wearer_id) WHERE revoked_t_s IS NULL;
CREATE TABLE assignments (
  user_id bigint NOT NULL REFERENCES users (id) ON DELETE CASCADE,
  wearer_id text NOT NULL REFERENCES wearers (id) ON DELETE CASCADE,
  PRIMARY KEY (user_id, wearer_id)
);
CREATE INDEX assignments_wearer ON assignments (wearer_id);
CREATE TABLE access_log (
  id bigserial PRIMARY KEY,
  t_s double precision NOT NULL,
  count integer NOT NULL,
  user_id bigint NOT NULL,
  user_name text NOT NULL,
  token_id bigint,
  action text NOT NULL,
  wearer_id text NOT NULL,
  remote_addr text NOT NULL
);
CREATE INDEX access_log_time ON access_log (t_s);
CREATE INDEX access_log_wearer ON access_log (wearer_id, t_s);
)sql",
    // 2: the wearers list's overview, one row per wearer with summaries, kept by triggers in the
    // transaction that writes daily_summaries. The 14 days last_date-13 .. last_date as arrays
    // (index 1 .. 14; walking_s NULL and valid false where no summary), and the list's figures
    // for "today = last_date" precomputed. A list read for another today (after midnight, a home
    // offline) shifts the subscripts (s = today - last_date; out-of-range subscripts are NULL in
    // PostgreSQL) and computes those figures from the arrays instead.
    R"sql(
CREATE FUNCTION overview_mean(w double precision[], v boolean[], lo integer, hi integer) RETURNS double precision
  LANGUAGE sql IMMUTABLE PARALLEL SAFE
  AS $$ SELECT avg(w[j] ORDER BY j) FROM generate_series(lo, hi) AS j WHERE v[j] $$;
CREATE FUNCTION overview_valid_n(v boolean[], lo integer, hi integer) RETURNS integer
  LANGUAGE sql IMMUTABLE PARALLEL SAFE
  AS $$ SELECT count(*)::integer FROM generate_series(lo, hi) AS j WHERE v[j] $$;
CREATE TABLE wearer_overview (
  wearer_id text PRIMARY KEY REFERENCES wearers (id) ON DELETE CASCADE,
  last_date date NOT NULL,
  walking_s double precision[] NOT NULL CHECK (cardinality(walking_s) = 14),
  valid boolean[] NOT NULL CHECK (cardinality(valid) = 14),
  today_s double precision,
  week_s double precision,
  base_s double precision,
  invalid_n integer NOT NULL
);
CREATE FUNCTION refresh_wearer_overview(wid text) RETURNS void LANGUAGE sql AS $$
  INSERT INTO wearer_overview AS o (wearer_id, last_date, walking_s, valid, today_s, week_s, base_s, invalid_n)
  SELECT wid, a.d, a.w, a.v, a.w[14], overview_mean(a.w, a.v, 8, 14), overview_mean(a.w, a.v, 1, 7),
         7 - overview_valid_n(a.v, 7, 13)
  FROM (SELECT m.d,
               array(SELECT s.walking_s FROM generate_series(0, 13) AS g(k)
                     LEFT JOIN daily_summaries s ON s.wearer_id = wid AND s.date = m.d - 13 + g.k ORDER BY g.k) AS w,
               array(SELECT coalesce(s.valid, false) FROM generate_series(0, 13) AS g(k)
                     LEFT JOIN daily_summaries s ON s.wearer_id = wid AND s.date = m.d - 13 + g.k ORDER BY g.k) AS v
        FROM (SELECT max(date) AS d FROM daily_summaries WHERE wearer_id = wid) AS m WHERE m.d IS NOT NULL) AS a
  ON CONFLICT (wearer_id) DO UPDATE SET last_date = excluded.last_date, walking_s = excluded.walking_s,
    valid = excluded.valid, today_s = excluded.today_s, week_s = excluded.week_s, base_s = excluded.base_s,
    invalid_n = excluded.invalid_n
$$;
CREATE FUNCTION refresh_overviews_of_rows() RETURNS trigger LANGUAGE plpgsql AS $$
BEGIN
  PERFORM refresh_wearer_overview(x.wearer_id) FROM (SELECT DISTINCT wearer_id FROM new_rows) AS x;
  RETURN NULL;
END $$;
CREATE TRIGGER daily_summaries_overview_ins AFTER INSERT ON daily_summaries
  REFERENCING NEW TABLE AS new_rows FOR EACH STATEMENT EXECUTE FUNCTION refresh_overviews_of_rows();
CREATE TRIGGER daily_summaries_overview_upd AFTER UPDATE ON daily_summaries
  REFERENCING NEW TABLE AS new_rows FOR EACH STATEMENT EXECUTE FUNCTION refresh_overviews_of_rows();
SELECT refresh_wearer_overview(id) FROM wearers;
)sql",
    // 3: failed logins counted in the database, so that every hub over it shares one limiter
    // (server/hub/pg_login_limiter.hpp); key "u:" + user name or "a:" + address.
    R"sql(
CREATE TABLE login_failures (
  key text PRIMARY KEY,
  window_start_s double precision NOT NULL,
  failures integer NOT NULL,
  locked_until_s double precision NOT NULL,
  forget_at_s double precision NOT NULL
);
CREATE INDEX login_failures_forget ON login_failures (forget_at_s);
)sql",
    // 4: data quality: the sensors with a fault declared during an episode (bit k for sensor k,
    // 0: all sound), as the home's SQLite episodes.faulty_sensors (schema 8 there).
    R"sql(
ALTER TABLE episodes ADD COLUMN faulty_sensors integer NOT NULL DEFAULT 0;
ALTER TABLE in_progress ADD COLUMN faulty_sensors integer NOT NULL DEFAULT 0;
)sql",
};

constexpr std::int64_t migration_lock = 0x696e736f6c6564;  // "insoled"

}  // namespace

int hub_version(connection& c) {
  c.exec(
      "CREATE TABLE IF NOT EXISTS schema_migrations (version integer PRIMARY KEY, applied_at timestamptz NOT NULL "
      "DEFAULT now())");
  const auto r = c.query("SELECT coalesce(max(version), 0) FROM schema_migrations");
  return static_cast<int>(r.integer(0, 0));
}

void migrate_hub(connection& c) {
  for (;;) {
    transaction tx(c);
    c.run("SELECT pg_advisory_xact_lock($1)", migration_lock);
    const int have = hub_version(c);
    if (have > hub_schema_version)
      throw std::runtime_error("the hub database has schema version " + std::to_string(have) +
                               ", newer than this program's " + std::to_string(hub_schema_version));
    if (have == hub_schema_version) {
      tx.commit();
      return;
    }
    c.exec(migrations[static_cast<std::size_t>(have)]);
    c.run("INSERT INTO schema_migrations (version) VALUES ($1)", have + 1);
    tx.commit();
  }
}

}  // namespace insoled::db::pg
