#include "server/hub/pg_wearer_store.hpp"

#include <cstdlib>

#include "db/postgres/hub_records.hpp"
#include "db/time_zone_file.hpp"

namespace insoled::server::hub {

namespace {

using nlohmann::json;

bool is_admin(const http::caller& who) { return who.role == http::caller_role::admin && who.device_wearer_id.empty(); }

// The numeric sorts' key over the list's columns (position_of in server/http/wearer_overview.cpp
// computes the same from a row, for the cursor); NULL for name and id.
std::string sort_key(const http::wearer_list_query& q) {
  switch (q.sort) {
    case http::wearer_sort::walking_today: return "coalesce(today_s, 0)";
    case http::wearer_sort::today_vs_baseline: return "CASE WHEN base_s > 0 THEN coalesce(today_s, 0) / base_s END";
    case http::wearer_sort::week_vs_baseline: return "CASE WHEN base_s > 0 THEN week_s / base_s END";
    case http::wearer_sort::invalid_days: return "invalid_n::float8";
    case http::wearer_sort::last_sample: return "last_sample_t_s";
    default: return "NULL::float8";
  }
}

// Over the overview's 14-day arrays shifted by sh (a wearer whose newest summary is not today's):
// the valid days' walking summed over the 7 days from subscript first + sh, and their count,
// written out term by term in date order. Out-of-range subscripts are NULL, so they count as
// invalid; the sum's order is avg()'s and overview_of's, so the mean is bit for bit theirs.
// Plain arithmetic per row: no function call, no subquery.
std::string shifted_sum(int first, bool count) {
  std::string out = "(";
  for (int j = first; j < first + 7; ++j) {
    const std::string at = "[" + std::to_string(j) + " + sh]";
    if (j > first) out += " + ";
    out += "CASE WHEN ov" + at + " THEN " + (count ? std::string("1") : "ow" + at) + " ELSE 0 END";
  }
  return out + ")";
}

std::string shifted_mean(int first) {
  return "CASE WHEN " + shifted_sum(first, true) + " > 0 THEN " + shifted_sum(first, false) + " / " +
         shifted_sum(first, true) + " END";
}

// The ORDER BY of each sort: fixed SQL, never a parameter's text.
std::string order_by(const http::wearer_list_query& q) {
  const std::string dir = q.descending ? " DESC" : " ASC";
  switch (q.sort) {
    case http::wearer_sort::name: return "name COLLATE \"C\"" + dir + ", id COLLATE \"C\"";
    case http::wearer_sort::id: return "id COLLATE \"C\"" + dir;
    default: return "k" + dir + " NULLS LAST, id COLLATE \"C\"";
  }
}

// The rows after the cursor (c: has, its key ck, name cn, id ci), in the order above: fixed SQL.
std::string after_cursor(const http::wearer_list_query& q) {
  const char* cmp = q.descending ? "<" : ">";
  switch (q.sort) {
    case http::wearer_sort::name:
      return std::string("(name COLLATE \"C\" ") + cmp + " c.cn OR (name = c.cn AND id COLLATE \"C\" > c.ci))";
    case http::wearer_sort::id: return std::string("id COLLATE \"C\" ") + cmp + " c.ci";
    default:
      return std::string("(CASE WHEN c.ck IS NULL THEN k IS NULL AND id COLLATE \"C\" > c.ci ELSE k ") + cmp +
             " c.ck OR (k = c.ck AND id COLLATE \"C\" > c.ci) OR k IS NULL END)";
  }
}

// "2026-12-10 3600.5 true,2026-12-11 ..." (the query's last7) into the overview's week.
void read_last7(std::string_view text, core::civil_date today, http::walking_overview& o) {
  const long t = core::days_from_civil(today);
  while (!text.empty()) {
    const auto comma = text.find(',');
    const auto item = text.substr(0, comma);
    const auto sp1 = item.find(' '), sp2 = item.rfind(' ');
    if (sp1 != std::string_view::npos && sp2 > sp1) {
      const auto date = core::parse_civil_date(item.substr(0, sp1));
      const double walking = std::strtod(std::string(item.substr(sp1 + 1, sp2 - sp1 - 1)).c_str(), nullptr);
      if (date) {
        const long age = t - core::days_from_civil(*date);
        if (age >= 0 && age <= 6) {
          o.last_7d_walking_s[static_cast<std::size_t>(6 - age)] = walking;
          o.last_7d_valid[static_cast<std::size_t>(6 - age)] = item.substr(sp2 + 1) == "true";
        }
      }
    }
    if (comma == std::string_view::npos) break;
    text.remove_prefix(comma + 1);
  }
}

}  // namespace

core::time_zone pg_wearer_store::zone(const std::string& name) {
  std::lock_guard lock(zones_mutex_);
  auto it = zones_.find(name);
  if (it == zones_.end()) {
    core::time_zone tz = core::time_zone::utc();
    try {
      tz = db::load_time_zone(name);
    } catch (const std::exception&) {  // checked when the wearer was made; a zone removed since: UTC
    }
    it = zones_.emplace(name, std::move(tz)).first;
  }
  return it->second;
}

std::optional<http::wearer_view> pg_wearer_store::find(std::string_view id, const http::caller& who) {
  if (!who.device_wearer_id.empty()) return std::nullopt;
  const auto row = pool_.with([&](db::pg::connection& c) {
    return c.run(
        "SELECT id, name, group_name, tz, height_m FROM wearers w WHERE id = $1 AND ($2 OR EXISTS "
        "(SELECT 1 FROM assignments a WHERE a.user_id = $3 AND a.wearer_id = w.id))",
        std::string(id), is_admin(who), who.user_id);
  });
  if (row.rows() == 0) return std::nullopt;
  http::wearer_view w;
  w.id = std::string(row.text(0, 0));
  w.name = std::string(row.text(0, 1));
  w.group = std::string(row.text(0, 2));
  w.tz = zone(std::string(row.text(0, 3)));
  w.height_m = row.real(0, 4);
  return w;
}

http::wearer_list_page pg_wearer_store::list(const http::wearer_list_query& q, const http::caller& who, double now_s) {
  http::wearer_list_page page;
  if (!who.device_wearer_id.empty()) return page;
  // One scan of the wearers one may see with their overview row (db/postgres/hub_schema.cpp,
  // migration 2: the figures precomputed for today = the newest summary's date, else computed
  // from its 14-day arrays shifted by sh days, inline), "today" once per time zone, the sort key, the
  // rows after the cursor, and the week's text only for the page's rows. No summary row is read.
  const std::string order = order_by(q);
  const std::string sql =
      "WITH z AS (SELECT t.tz, (to_timestamp($1::float8) AT TIME ZONE t.tz)::date AS today "
      "FROM (SELECT DISTINCT tz FROM wearers) t), "
      "v AS (SELECT w.id, w.name, w.group_name, w.tz, w.height_m, z.today, s.link, s.state, s.last_sample_t_s, "
      "s.received_t_s, o.last_date, o.walking_s AS ow, o.valid AS ov, o.today_s AS t0, o.week_s AS w0, "
      "o.base_s AS b0, o.invalid_n AS i0, z.today - o.last_date AS sh FROM wearers w JOIN z ON z.tz = w.tz "
      "LEFT JOIN wearer_status s ON s.wearer_id = w.id LEFT JOIN wearer_overview o ON o.wearer_id = w.id "
      "WHERE $2 OR EXISTS (SELECT 1 FROM assignments a WHERE a.user_id = $3 AND a.wearer_id = w.id)), "
      "r AS (SELECT v.*, CASE WHEN sh = 0 THEN t0 ELSE ow[14 + sh] END AS today_s, "
      "CASE WHEN sh = 0 THEN w0 ELSE " +
      shifted_mean(8) +
      " END AS week_s, "
      "CASE WHEN sh = 0 THEN b0 ELSE " +
      shifted_mean(1) +
      " END AS base_s, "
      "coalesce(CASE WHEN sh = 0 THEN i0 ELSE 7 - " +
      shifted_sum(7, true) +
      " END, 7) AS invalid_n "
      "FROM v), "
      "kk AS (SELECT r.*, " +
      sort_key(q) +
      " AS k, count(*) OVER () AS total FROM r), "
      "c AS (SELECT $5::boolean AS has, $6::float8 AS ck, $7::text AS cn, $8::text AS ci), "
      "p AS (SELECT kk.* FROM kk, c WHERE NOT c.has OR " +
      after_cursor(q) + " ORDER BY " + order +
      " LIMIT $4) "
      "SELECT id, name, group_name, tz, height_m, to_char(today, 'YYYY-MM-DD'), link, state, last_sample_t_s, "
      "received_t_s, today_s, week_s, base_s, invalid_n, "
      "(SELECT string_agg(to_char(p.last_date - 14 + j, 'YYYY-MM-DD') || ' ' || p.ow[j]::text || ' ' || "
      "p.ov[j]::text, ',' ORDER BY j) FROM generate_series(8 + p.sh, 14 + p.sh) AS j WHERE p.ow[j] IS NOT NULL), "
      "total FROM p ORDER BY " +
      order;
  const auto& at = q.after;
  const auto r = pool_.with([&](db::pg::connection& c) {
    return c.run(sql, now_s, is_admin(who), who.user_id, static_cast<std::int64_t>(q.limit) + 1, at.has_value(),
                 at ? at->key : std::optional<double>(), at ? at->name : std::string(), at ? at->id : std::string());
  });
  for (int i = 0; i < r.rows(); ++i) {
    page.total = static_cast<std::size_t>(r.integer(i, 15));
    if (page.rows.size() == q.limit) {
      page.more = true;
      break;
    }
    http::wearer_row row;
    auto& w = row.wearer;
    w.id = std::string(r.text(i, 0));
    w.name = std::string(r.text(i, 1));
    w.group = std::string(r.text(i, 2));
    w.tz = zone(std::string(r.text(i, 3)));
    w.height_m = r.real(i, 4);
    const auto today = core::parse_civil_date(r.text(i, 5)).value_or(core::civil_date{1970, 1, 1});
    row.walking.today = core::to_string(today);
    row.live.link = r.is_null(i, 6) ? "unknown" : std::string(r.text(i, 6));
    if (!r.is_null(i, 7)) row.live.state = std::string(r.text(i, 7));
    row.live.last_sample_t_s = r.real_or_null(i, 8);
    if (const auto received = r.real_or_null(i, 9)) row.live.status_age_s = now_s - *received;
    row.walking.today_walking_s = r.real_or_null(i, 10);
    row.walking.week_walking_s = r.real_or_null(i, 11);
    row.walking.baseline_walking_s = r.real_or_null(i, 12);
    row.walking.invalid_days_7d = static_cast<int>(r.integer(i, 13));
    if (!r.is_null(i, 14)) read_last7(r.text(i, 14), today, row.walking);
    page.rows.push_back(std::move(row));
  }
  if (r.rows() == 0 && at) {  // past the end: the total still
    const auto n = pool_.with([&](db::pg::connection& c) {
      return c
          .run(
              "SELECT count(*) FROM wearers w WHERE $1 OR EXISTS (SELECT 1 FROM assignments a WHERE "
              "a.user_id = $2 AND a.wearer_id = w.id)",
              is_admin(who), who.user_id)
          .integer(0, 0);
    });
    page.total = static_cast<std::size_t>(n);
  }
  return page;
}

std::vector<core::daily_summary> pg_wearer_store::summaries(const http::wearer_view& w, core::civil_date first,
                                                            core::civil_date last) {
  return pool_.with([&](db::pg::connection& c) { return db::pg::get_summaries(c, w.id, first, last); });
}

std::vector<core::episode> pg_wearer_store::episodes(const http::wearer_view& w, const db::episode_page_query& q) {
  db::pg::episode_range r{q.from_t_s, q.to_t_s, q.state, q.before_start_t_s, q.limit};
  return pool_.with([&](db::pg::connection& c) { return db::pg::get_episodes(c, w.id, r); });
}

std::optional<core::episode> pg_wearer_store::in_progress(const http::wearer_view& w) {
  return pool_.with([&](db::pg::connection& c) { return db::pg::get_in_progress(c, w.id); });
}

std::vector<core::gap> pg_wearer_store::gaps(const http::wearer_view& w, double from_t_s, double to_t_s) {
  return pool_.with([&](db::pg::connection& c) { return db::pg::get_gaps(c, w.id, from_t_s, to_t_s); });
}

json pg_wearer_store::status(const http::wearer_view& w, double now_s) {
  const auto s = pool_.with([&](db::pg::connection& c) { return db::pg::get_status(c, w.id); });
  json doc;
  if (s) doc = json::parse(s->status_json, nullptr, false);
  if (!s || !doc.is_object())
    doc = {{"link", {{"state", "unknown"}}}, {"method", nullptr},   {"lag_s", nullptr},
           {"max_lag_s", nullptr},           {"samples", nullptr},  {"current", nullptr},
           {"episode_in_progress", nullptr}, {"uptime_s", nullptr}, {"version", nullptr}};
  doc["wearer_id"] = w.id;  // the hub's id (a home may call itself otherwise)
  doc["uplink"] = s ? json{{"received_t_s", s->received_t_s}, {"age_s", now_s - s->received_t_s}}
                    : json{{"received_t_s", nullptr}, {"age_s", nullptr}};
  return doc;
}

}  // namespace insoled::server::hub
