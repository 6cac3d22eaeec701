#include "server/hub/pg_wearer_store.hpp"

#include <cstdlib>

#include "db/postgres/hub_records.hpp"
#include "db/time_zone_file.hpp"

namespace insoled::server::hub {

namespace {

using nlohmann::json;

bool is_admin(const http::caller& who) { return who.role == http::caller_role::admin && who.device_wearer_id.empty(); }

// The ORDER BY of each sort: fixed SQL, never a parameter's text.
std::string order_by(const http::wearer_list_query& q) {
  const std::string dir = q.descending ? " DESC" : " ASC";
  switch (q.sort) {
    case http::wearer_sort::name: return "name COLLATE \"C\"" + dir + ", id COLLATE \"C\"";
    case http::wearer_sort::id: return "id COLLATE \"C\"" + dir;
    case http::wearer_sort::walking_today: return "coalesce(today_s, 0)" + dir + ", id COLLATE \"C\"";
    case http::wearer_sort::today_vs_baseline:
      return "CASE WHEN base_s > 0 THEN coalesce(today_s, 0) / base_s END" + dir + " NULLS LAST, id COLLATE \"C\"";
    case http::wearer_sort::week_vs_baseline:
      return "CASE WHEN base_s > 0 THEN week_s / base_s END" + dir + " NULLS LAST, id COLLATE \"C\"";
    case http::wearer_sort::invalid_days: return "invalid_n" + dir + ", id COLLATE \"C\"";
    case http::wearer_sort::last_sample: return "last_sample_t_s" + dir + " NULLS LAST, id COLLATE \"C\"";
  }
  return "id";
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
  // The order and the page from numeric aggregates over one join of the wearers' last 14 days
  // (a hash join, not a subquery per wearer); the week's text only for the page's rows.
  const std::string order = order_by(q);
  const std::string sql =
      "WITH v AS (SELECT w.id, w.name, w.group_name, w.tz, w.height_m, "
      "(to_timestamp($1::float8) AT TIME ZONE w.tz)::date AS today FROM wearers w "
      "WHERE $2 OR EXISTS (SELECT 1 FROM assignments a WHERE a.user_id = $3 AND a.wearer_id = w.id)), "
      "d AS (SELECT ds.wearer_id, max(ds.walking_s) FILTER (WHERE ds.date = v.today) AS today_s, "
      "avg(ds.walking_s) FILTER (WHERE ds.date > v.today - 7 AND ds.valid) AS week_s, "
      "avg(ds.walking_s) FILTER (WHERE ds.date <= v.today - 7 AND ds.valid) AS base_s, "
      "7 - count(*) FILTER (WHERE ds.date >= v.today - 7 AND ds.date < v.today AND ds.valid) AS invalid_n "
      "FROM v JOIN daily_summaries ds ON ds.wearer_id = v.id AND ds.date > v.today - 14 AND ds.date <= v.today "
      "GROUP BY ds.wearer_id), "
      "r AS (SELECT v.*, s.link, s.state, s.last_sample_t_s, s.received_t_s, d.today_s, d.week_s, d.base_s, "
      "coalesce(d.invalid_n, 7) AS invalid_n, count(*) OVER () AS total FROM v "
      "LEFT JOIN wearer_status s ON s.wearer_id = v.id LEFT JOIN d ON d.wearer_id = v.id), "
      "p AS (SELECT * FROM r ORDER BY " +
      order +
      " LIMIT $4 OFFSET $5) "
      "SELECT id, name, group_name, tz, height_m, to_char(today, 'YYYY-MM-DD'), link, state, last_sample_t_s, "
      "received_t_s, today_s, week_s, base_s, invalid_n, "
      "(SELECT string_agg(to_char(x.date, 'YYYY-MM-DD') || ' ' || x.walking_s::text || ' ' || x.valid::text, ',' "
      "ORDER BY x.date) FROM daily_summaries x WHERE x.wearer_id = p.id AND x.date > p.today - 7 AND x.date <= "
      "p.today), "
      "total FROM p ORDER BY " +
      order;
  const auto r = pool_.with([&](db::pg::connection& c) {
    return c.run(sql, now_s, is_admin(who), who.user_id, static_cast<std::int64_t>(q.limit),
                 static_cast<std::int64_t>(q.offset));
  });
  for (int i = 0; i < r.rows(); ++i) {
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
    page.total = static_cast<std::size_t>(r.integer(i, 15));
    page.rows.push_back(std::move(row));
  }
  if (r.rows() == 0 && q.offset > 0) {  // past the end: the total still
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
    doc = {{"link", {{"state", "unknown"}}},
           {"method", nullptr},
           {"lag_s", nullptr},
           {"samples", nullptr},
           {"current", nullptr},
           {"episode_in_progress", nullptr},
           {"uptime_s", nullptr},
           {"version", nullptr}};
  doc["wearer_id"] = w.id;  // the hub's id (a home may call itself otherwise)
  doc["uplink"] = s ? json{{"received_t_s", s->received_t_s}, {"age_s", now_s - s->received_t_s}}
                    : json{{"received_t_s", nullptr}, {"age_s", nullptr}};
  return doc;
}

}  // namespace insoled::server::hub
