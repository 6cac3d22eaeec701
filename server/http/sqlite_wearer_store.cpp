#include "server/http/sqlite_wearer_store.hpp"

#include <algorithm>

#include "core/base/written_resolution.hpp"
#include "server/base/host_clock_watch.hpp"
#include "server/http/api_error.hpp"
#include "server/http/status_json.hpp"
#include "server/records/activity_json.hpp"

namespace insoled::server::http {

namespace {

db::reader_pool& pool_of(const wearer_view& w) {
  if (!w.store)
    throw api_error(boost::beast::http::status::service_unavailable, "store_unavailable",
                    "this daemon stores nothing (storage.database is empty)");
  return *w.store;
}

}  // namespace

std::optional<wearer_view> sqlite_wearer_store::find(std::string_view id, const caller&) {
  if (const auto* w = find_wearer(wearers_, id)) return *w;
  return std::nullopt;
}

wearer_list_page sqlite_wearer_store::list(const wearer_list_query& q, const caller&, double now_s) {
  wearer_list_page page;
  std::vector<wearer_row> rows;
  for (const auto& w : wearers_) {
    wearer_row r{w, {}, {}};
    const auto s = w.status->snapshot(now_s);
    r.live.link = std::string(to_string(s.link));
    if (s.current) {
      r.live.state = records::state_name(s.current->sample.st);
      r.live.last_sample_t_s = s.current->sample.t_s;
    }
    const auto today = w.tz.local_date(now_s);
    std::vector<core::daily_summary> days;
    if (w.store)
      days = w.store->with_reader([&](db::store_reader& reader) {
        return reader.summaries(core::civil_from_days(core::days_from_civil(today) - 13), today);
      });
    r.walking = overview_of(days, today);
    rows.push_back(std::move(r));
  }
  std::sort(rows.begin(), rows.end(), [&](const wearer_row& a, const wearer_row& b) { return comes_before(a, b, q); });
  page.total = rows.size();
  for (const auto& r : rows) {
    if (q.after && !comes_before(*q.after, position_of(r, q), q)) continue;
    if (page.rows.size() == q.limit) {
      page.more = true;
      break;
    }
    page.rows.push_back(r);
  }
  return page;
}

std::vector<core::daily_summary> sqlite_wearer_store::summaries(const wearer_view& w, core::civil_date first,
                                                                core::civil_date last) {
  return pool_of(w).with_reader([&](db::store_reader& r) { return r.summaries(first, last); });
}

std::vector<core::episode> sqlite_wearer_store::episodes(const wearer_view& w, const db::episode_page_query& q) {
  return pool_of(w).with_reader([&](db::store_reader& r) { return r.episodes(q); });
}

std::optional<core::episode> sqlite_wearer_store::in_progress(const wearer_view& w) {
  return pool_of(w).with_reader([&](db::store_reader& r) { return r.in_progress(); });
}

std::vector<core::gap> sqlite_wearer_store::gaps(const wearer_view& w, double from_t_s, double to_t_s) {
  return pool_of(w).with_reader([&](db::store_reader& r) { return r.gaps(from_t_s, to_t_s); });
}

nlohmann::json sqlite_wearer_store::status(const wearer_view& w, double now_s) {
  auto doc = status_document(w, w.status->snapshot(now_s), version_, now_s);
  // The host's wall clock minus the record's time (server/base/host_clock_watch.hpp): not 0 once
  // the clock stepped while the daemon ran.
  doc["host_clock_offset_s"] = core::round_to_ms(host_clock_offset_s());
  return doc;
}

}  // namespace insoled::server::http
