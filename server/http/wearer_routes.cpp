#include "server/http/wearer_routes.hpp"

#include <bit>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "server/http/activity_export.hpp"
#include "server/http/api_error.hpp"
#include "server/http/episode_listing.hpp"
#include "server/http/query_params.hpp"
#include "server/http/time_text.hpp"
#include "server/records/activity_json.hpp"

namespace insoled::server::http {

namespace {

using beast_http::status;
using nlohmann::json;

constexpr std::size_t max_episode_limit = 1000;
constexpr long max_summary_days = 3700;

response json_response(const request& req, const json& body) {
  auto res = make_response(req, status::ok, json_text(body), "application/json");
  res.set(beast_http::field::cache_control, "no-store");
  return res;
}

export_wearer export_of(const wearer_view& w) { return {w.id, w.name, &w.tz}; }

// Runs f() against the store; 503 when it cannot be read (api_error passes as it is).
template <class F>
auto read_store(F&& f) {
  try {
    return f();
  } catch (const api_error&) {
    throw;
  } catch (const std::exception& e) {
    api_error err(status::service_unavailable, "store_unavailable",
                  std::string("the store cannot be read: ") + e.what());
    err.retry_after_s = 5;
    throw err;
  }
}

double instant_param(const query_params& q, const char* name, const core::time_zone& tz, double fallback, bool end) {
  const auto text = q.get(name);
  if (!text) return fallback;
  const auto t = parse_instant(*text, tz, end);
  if (!t)
    throw bad_parameter(name,
                        "expected an ISO-8601 time with an offset (2026-12-16T08:30:00+01:00) or a date "
                        "(2026-12-16) in the wearer's zone " +
                            tz.name() + ", got \"" + *text + "\"");
  return *t;
}

core::civil_date date_param(const query_params& q, const char* name, core::civil_date fallback) {
  const auto text = q.get(name);
  if (!text) return fallback;
  const auto d = core::parse_civil_date(*text);
  if (!d) throw bad_parameter(name, "expected a date YYYY-MM-DD, got \"" + *text + "\"");
  return *d;
}

std::string cursor_text(double before_start_t_s) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "c1%016llx",
                static_cast<unsigned long long>(std::bit_cast<std::uint64_t>(before_start_t_s)));
  return buf;
}

std::optional<double> parse_cursor(const std::string& text) {
  if (text.size() != 18 || !text.starts_with("c1")) return std::nullopt;
  std::uint64_t bits = 0;
  for (std::size_t i = 2; i < text.size(); ++i) {
    const char c = text[i];
    const int v = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
    if (v < 0) return std::nullopt;
    bits = bits << 4 | static_cast<std::uint64_t>(v);
  }
  const double t = std::bit_cast<double>(bits);
  if (!std::isfinite(t)) return std::nullopt;
  return t;
}

std::optional<core::state> state_param(const query_params& q) {
  const auto text = q.get("state");
  if (!text) return std::nullopt;
  for (auto s : {core::state::standing, core::state::walking, core::state::off_feet})
    if (*text == records::state_name(s)) return s;
  throw bad_parameter("state", "expected standing, walking or off_feet, got \"" + *text + "\"");
}

enum class export_format { as_json, csv, fhir };

export_format format_of(const request& req, const query_params& q, bool fhir_allowed) {
  if (const auto f = q.get("format")) {
    if (*f == "json") return export_format::as_json;
    if (*f == "csv") return export_format::csv;
    if (*f == "fhir" && fhir_allowed) return export_format::fhir;
    throw bad_parameter("format",
                        std::string("expected json, csv") + (fhir_allowed ? " or fhir" : "") + ", got \"" + *f + "\"");
  }
  const auto accept = req[beast_http::field::accept];
  if (accept.find("text/csv") != std::string_view::npos) return export_format::csv;
  if (fhir_allowed && accept.find("application/fhir+json") != std::string_view::npos) return export_format::fhir;
  return export_format::as_json;
}

std::size_t limit_param(const query_params& q, std::size_t fallback) {
  const auto l = q.get("limit");
  if (!l) return fallback;
  char* end = nullptr;
  const long v = std::strtol(l->c_str(), &end, 10);
  if (l->empty() || *end != '\0' || v < 1 || v > static_cast<long>(max_episode_limit))
    throw bad_parameter("limit", "expected an integer from 1 to 1000, got \"" + *l + "\"");
  return static_cast<std::size_t>(v);
}

json optional_number(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

// One row of GET /wearers (docs/api.md): who, the state of the moment, the week's walking.
json wearer_row_json(const wearer_row& r) {
  const auto& w = r.wearer;
  const auto& o = r.walking;
  json j = {{"id", w.id},
            {"name", w.name},
            {"group", w.group},
            {"tz", w.tz.name()},
            {"height_m", w.height_m > 0 ? json(w.height_m) : json(nullptr)},
            {"link", r.live.link},
            {"state", r.live.state ? json(*r.live.state) : json(nullptr)},
            {"last_sample_t_s", optional_number(r.live.last_sample_t_s)},
            {"last_sample", r.live.last_sample_t_s ? json(iso_local(*r.live.last_sample_t_s, w.tz)) : json(nullptr)},
            {"status_age_s", optional_number(r.live.status_age_s)},
            {"today", o.today},
            {"walking_today_s", o.today_walking_s.value_or(0)},
            {"week_walking_s", optional_number(o.week_walking_s)},
            {"baseline_walking_s", optional_number(o.baseline_walking_s)},
            {"today_vs_baseline", optional_number(today_vs_baseline(o))},
            {"week_vs_baseline", optional_number(week_vs_baseline(o))},
            {"invalid_days_7d", o.invalid_days_7d}};
  json days = json::array();
  const auto today = core::parse_civil_date(o.today);
  for (std::size_t i = 0; i < 7; ++i) {
    const auto date =
        today ? core::to_string(core::civil_from_days(core::days_from_civil(*today) - 6 + static_cast<long>(i)))
              : std::string();
    days.push_back(
        {{"date", date}, {"walking_s", optional_number(o.last_7d_walking_s[i])}, {"valid", o.last_7d_valid[i]}});
  }
  j["last_7d"] = std::move(days);
  return j;
}

wearer_sort sort_param(const query_params& q, bool& descending) {
  descending = false;
  auto text = q.get("sort");
  if (!text) return wearer_sort::name;
  std::string key = *text;
  if (!key.empty() && key.front() == '-') {
    descending = true;
    key.erase(0, 1);
  }
  static const std::pair<const char*, wearer_sort> keys[] = {{"name", wearer_sort::name},
                                                             {"id", wearer_sort::id},
                                                             {"walking_today", wearer_sort::walking_today},
                                                             {"today_vs_baseline", wearer_sort::today_vs_baseline},
                                                             {"week_vs_baseline", wearer_sort::week_vs_baseline},
                                                             {"invalid_days", wearer_sort::invalid_days},
                                                             {"last_sample", wearer_sort::last_sample}};
  for (const auto& [name, s] : keys)
    if (key == name) return s;
  throw bad_parameter("sort",
                      "expected name, id, walking_today, today_vs_baseline, week_vs_baseline, invalid_days or "
                      "last_sample (a leading - for descending), got \"" +
                          *text + "\"");
}

// The wearers list's cursor: "w1" and hex of [sort, descending, has key, the key's 8 bytes (when
// it has one), the name's length (2 bytes) and bytes (sort by name), the id]. Opaque to clients;
// bound to the sort it was made for.
std::string list_cursor_text(const list_position& p, const wearer_list_query& q) {
  std::string raw;
  raw += static_cast<char>(q.sort);
  raw += static_cast<char>(q.descending ? 1 : 0);
  raw += static_cast<char>(p.key ? 1 : 0);
  if (p.key) {
    const auto bits = std::bit_cast<std::uint64_t>(*p.key);
    for (int i = 7; i >= 0; --i) raw += static_cast<char>((bits >> (8 * i)) & 0xff);
  }
  if (q.sort == wearer_sort::name) {
    raw += static_cast<char>((p.name.size() >> 8) & 0xff);
    raw += static_cast<char>(p.name.size() & 0xff);
    raw += p.name;
  }
  raw += p.id;
  static constexpr char hex[] = "0123456789abcdef";
  std::string out = "w1";
  for (unsigned char c : raw) {
    out += hex[c >> 4];
    out += hex[c & 15];
  }
  return out;
}

std::optional<list_position> list_cursor_param(const query_params& q, const wearer_list_query& lq) {
  const auto c = q.get("cursor");
  if (!c) return std::nullopt;
  const auto bad = [] { return bad_parameter("cursor", "not a cursor this server gave out for this sort"); };
  if (c->size() < 8 || c->size() > 1200 || !c->starts_with("w1") || c->size() % 2) throw bad();
  std::string raw;
  for (std::size_t i = 2; i < c->size(); i += 2) {
    int v = 0;
    for (const char ch : c->substr(i, 2)) {
      const int d = ch >= '0' && ch <= '9' ? ch - '0' : ch >= 'a' && ch <= 'f' ? ch - 'a' + 10 : -1;
      if (d < 0) throw bad();
      v = v * 16 + d;
    }
    raw += static_cast<char>(v);
  }
  std::string_view r(raw);
  if (static_cast<unsigned char>(r[0]) != static_cast<unsigned>(lq.sort) || r[1] != (lq.descending ? 1 : 0) ||
      (r[2] != 0 && r[2] != 1))
    throw bad();
  list_position p;
  const bool has_key = r[2] == 1;
  r.remove_prefix(3);
  if (has_key) {
    if (r.size() < 8) throw bad();
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits = bits << 8 | static_cast<unsigned char>(r[static_cast<std::size_t>(i)]);
    p.key = std::bit_cast<double>(bits);
    if (!std::isfinite(*p.key)) throw bad();
    r.remove_prefix(8);
  }
  if (lq.sort == wearer_sort::name) {
    if (r.size() < 2) throw bad();
    const std::size_t n = static_cast<unsigned char>(r[0]) * 256u + static_cast<unsigned char>(r[1]);
    if (r.size() < 2 + n) throw bad();
    p.name = std::string(r.substr(2, n));
    r.remove_prefix(2 + n);
  }
  if (r.empty() || r.size() > 64) throw bad();
  p.id = std::string(r);
  return p;
}

}  // namespace

wearer_routes::wearer_routes(wearer_store& store, access_gate& gate, double summaries_cache_s)
    : store_(store), gate_(gate), summaries_cache_(summaries_cache_s, 64) {}

response wearer_routes::handle(const request& req, const std::vector<std::string_view>& seg, std::string_view query,
                               const caller& who, std::string_view remote_address, double now_s) {
  if (req.method() != beast_http::verb::get) {
    api_error e(status::method_not_allowed, "method_not_allowed", "only GET is allowed here");
    e.allow = "GET";
    throw e;
  }
  if (seg.size() == 1) return wearers(req, query, who, now_s);
  const auto w = read_store([&] { return store_.find(seg[1], who); });
  if (!w) throw api_error(status::not_found, "not_found", "no wearer with id \"" + std::string(seg[1]) + "\"");
  const auto what = seg.size() == 3   ? std::string(seg[2])
                    : seg.size() == 4 ? std::string(seg[2]) + "/" + std::string(seg[3])
                                      : std::string();
  response res;
  if (what == "status")
    res = status(req, *w, query, now_s);
  else if (what == "episodes")
    res = episodes(req, *w, query, now_s);
  else if (what == "gaps")
    res = gaps(req, *w, query, now_s);
  else if (what == "summaries/daily")
    res = summaries(req, *w, query, now_s);
  else
    throw api_error(status::not_found, "not_found", "no such resource of a wearer");
  gate_.record_access(who, what, w->id, remote_address, now_s);
  return res;
}

response wearer_routes::wearers(const request& req, std::string_view query, const caller& who, double now_s) {
  const query_params q(query);
  q.allow_only({"limit", "cursor", "sort"});
  wearer_list_query lq;
  lq.limit = limit_param(q, 100);
  lq.sort = sort_param(q, lq.descending);
  lq.after = list_cursor_param(q, lq);
  const auto page = read_store([&] { return store_.list(lq, who, now_s); });
  json list = json::array();
  for (const auto& r : page.rows) list.push_back(wearer_row_json(r));
  json body = {{"wearers", std::move(list)}, {"total", page.total}, {"next_cursor", nullptr}};
  if (page.more && !page.rows.empty()) body["next_cursor"] = list_cursor_text(position_of(page.rows.back(), lq), lq);
  return json_response(req, body);
}

response wearer_routes::status(const request& req, const wearer_view& w, std::string_view query, double now_s) {
  query_params(query).allow_only({});
  return json_response(req, read_store([&] { return store_.status(w, now_s); }));
}

response wearer_routes::episodes(const request& req, const wearer_view& w, std::string_view query, double now_s) {
  const query_params q(query);
  q.allow_only({"from", "to", "state", "limit", "cursor", "format"});
  db::episode_page_query page;
  page.to_t_s = instant_param(q, "to", w.tz, now_s + 1, true);
  page.from_t_s = instant_param(q, "from", w.tz, page.to_t_s - 86400, false);
  if (page.from_t_s >= page.to_t_s) throw bad_parameter("from", "must be before to");
  page.state = state_param(q);
  const std::size_t limit = limit_param(q, 100);
  if (const auto c = q.get("cursor")) {
    page.before_start_t_s = parse_cursor(*c);
    if (!page.before_start_t_s) throw bad_parameter("cursor", "not a cursor this server gave out");
  }
  const auto format = format_of(req, q, false);
  const auto result = read_store([&] {
    return list_episodes([&] { return store_.in_progress(w); },
                         [&](const db::episode_page_query& p) { return store_.episodes(w, p); }, page, limit);
  });
  const auto& out = result.episodes;
  const bool more = result.more;
  const auto ew = export_of(w);
  if (format == export_format::csv) {
    auto res = make_response(req, status::ok, episodes_csv(ew, out), "text/csv; charset=utf-8");
    res.set(beast_http::field::cache_control, "no-store");
    res.set(beast_http::field::content_disposition, "attachment; filename=\"insoled-" + w.id + "-episodes.csv\"");
    return res;
  }
  json list = json::array();
  for (const auto& e : out) list.push_back(episode_entry_json(ew, e));
  json body = {{"wearer_id", w.id}, {"tz", w.tz.name()}, {"episodes", std::move(list)}, {"next_cursor", nullptr}};
  if (more) body["next_cursor"] = cursor_text(out.back().episode.start_t_s);
  return json_response(req, body);
}

response wearer_routes::gaps(const request& req, const wearer_view& w, std::string_view query, double now_s) {
  const query_params q(query);
  q.allow_only({"from", "to"});
  const double to = instant_param(q, "to", w.tz, now_s + 1, true);
  const double from = instant_param(q, "from", w.tz, to - 86400, false);
  if (from >= to) throw bad_parameter("from", "must be before to");
  const auto gaps = read_store([&] { return store_.gaps(w, from, to); });
  json list = json::array();
  const auto ew = export_of(w);
  for (const auto& g : gaps) list.push_back(gap_entry_json(ew, g));
  return json_response(req, {{"wearer_id", w.id}, {"tz", w.tz.name()}, {"gaps", std::move(list)}});
}

response wearer_routes::summaries(const request& req, const wearer_view& w, std::string_view query, double now_s) {
  const query_params q(query);
  q.allow_only({"from", "to", "format"});
  const auto today = w.tz.local_date(now_s);
  const auto last = date_param(q, "to", today);
  const auto first = date_param(q, "from", core::civil_from_days(core::days_from_civil(last) - 29));
  if (first > last) throw bad_parameter("from", "must not be after to");
  if (core::days_from_civil(last) - core::days_from_civil(first) >= max_summary_days)
    throw bad_parameter("from", "at most " + std::to_string(max_summary_days) + " days at once");
  const auto format = format_of(req, q, true);
  const auto today_text = core::to_string(today);
  const std::string cache_key = w.id + ' ' + core::to_string(first) + ' ' + core::to_string(last) + ' ' + today_text;
  auto json_answer = [&](std::shared_ptr<const std::string> body) {  // shared with the cache, not copied
    auto res = make_response(req, status::ok, std::move(body), "application/json");
    res.set(beast_http::field::cache_control, "no-store");
    return res;
  };
  if (format == export_format::as_json)
    if (const auto cached = summaries_cache_.find(cache_key, now_s)) return json_answer(cached);
  const auto days = read_store([&] { return store_.summaries(w, first, last); });
  const auto ew = export_of(w);
  if (format == export_format::csv) {
    auto res = make_response(req, status::ok, summaries_csv(ew, days, today_text), "text/csv; charset=utf-8");
    res.set(beast_http::field::cache_control, "no-store");
    res.set(beast_http::field::content_disposition, "attachment; filename=\"insoled-" + w.id + "-daily-" +
                                                        core::to_string(first) + "-" + core::to_string(last) +
                                                        ".csv\"");
    return res;
  }
  if (format == export_format::fhir) {
    auto res =
        make_response(req, status::ok, json_text(summaries_fhir(ew, days, today_text, now_s)), "application/fhir+json");
    res.set(beast_http::field::cache_control, "no-store");
    return res;
  }
  auto text = std::make_shared<const std::string>(summaries_json_text(ew, days, today_text));
  summaries_cache_.put(cache_key, text, now_s);
  return json_answer(std::move(text));
}

}  // namespace insoled::server::http
