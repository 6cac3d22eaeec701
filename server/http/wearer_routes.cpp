#include "server/http/wearer_routes.hpp"

#include <bit>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "server/http/activity_json.hpp"
#include "server/http/activity_export.hpp"
#include "server/http/api_error.hpp"
#include "server/http/episode_listing.hpp"
#include "server/http/query_params.hpp"
#include "server/http/time_text.hpp"

namespace insoled::server::http {

namespace {

using nlohmann::json;
using beast_http::status;

constexpr std::size_t max_episode_limit = 1000;
constexpr long max_summary_days = 3700;

response json_response(const request& req, const json& body) {
  auto res = make_response(req, status::ok, json_text(body), "application/json");
  res.set(beast_http::field::cache_control, "no-store");
  return res;
}

export_wearer export_of(const wearer_view& w) { return {w.id, w.name, &w.tz}; }

// Runs f(reader) on the wearer's store; 503 when there is none or it cannot be read.
template <class F>
auto read_store(const wearer_view& w, F&& f) {
  if (!w.store) throw api_error(status::service_unavailable, "store_unavailable", "this daemon stores nothing (storage.database is empty)");
  try {
    return w.store->with_reader(std::forward<F>(f));
  } catch (const std::exception& e) {
    api_error err(status::service_unavailable, "store_unavailable", std::string("the store cannot be read: ") + e.what());
    err.retry_after_s = 5;
    throw err;
  }
}

double instant_param(const query_params& q, const char* name, const core::time_zone& tz, double fallback, bool end) {
  const auto text = q.get(name);
  if (!text) return fallback;
  const auto t = parse_instant(*text, tz, end);
  if (!t) throw bad_parameter(name, "expected an ISO-8601 time with an offset (2026-12-16T08:30:00+01:00) or a date "
                                    "(2026-12-16) in the wearer's zone " + tz.name() + ", got \"" + *text + "\"");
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
  std::snprintf(buf, sizeof buf, "c1%016llx", static_cast<unsigned long long>(std::bit_cast<std::uint64_t>(before_start_t_s)));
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
    if (*text == state_name(s)) return s;
  throw bad_parameter("state", "expected standing, walking or off_feet, got \"" + *text + "\"");
}

enum class export_format { as_json, csv, fhir };

export_format format_of(const request& req, const query_params& q, bool fhir_allowed) {
  if (const auto f = q.get("format")) {
    if (*f == "json") return export_format::as_json;
    if (*f == "csv") return export_format::csv;
    if (*f == "fhir" && fhir_allowed) return export_format::fhir;
    throw bad_parameter("format", std::string("expected json, csv") + (fhir_allowed ? " or fhir" : "") + ", got \"" + *f + "\"");
  }
  const auto accept = req[beast_http::field::accept];
  if (accept.find("text/csv") != std::string_view::npos) return export_format::csv;
  if (fhir_allowed && accept.find("application/fhir+json") != std::string_view::npos) return export_format::fhir;
  return export_format::as_json;
}

json link_json(const status_snapshot& s) {
  const auto& f = s.counters.frames;
  return {{"state", to_string(s.link)},
          {"source", s.source},
          {"last_error", s.last_error},
          {"counters",
           {{"frames", f.frames},
            {"crc_errors", f.crc_errors},
            {"bad_version", f.bad_version},
            {"out_of_range", f.out_of_range},
            {"bad_lines", f.bad_lines},
            {"bytes_skipped", f.bytes_skipped},
            {"lost_samples", f.lost_samples},
            {"connects", s.counters.connects},
            {"open_failures", s.counters.open_failures},
            {"link_downs", s.counters.link_downs},
            {"silences", s.counters.silences},
            {"gaps", s.counters.gaps},
            {"gap_s", s.counters.gap_s}}}};
}

}  // namespace

wearer_routes::wearer_routes(const wearer_list& wearers, access_gate& gate, std::string version,
                             double summaries_cache_s)
    : wearers_(wearers), gate_(gate), version_(std::move(version)), summaries_cache_(summaries_cache_s, 64) {}

response wearer_routes::handle(const request& req, const std::vector<std::string_view>& seg, std::string_view query,
                               const caller& who, std::string_view remote_address, double now_s) {
  if (req.method() != beast_http::verb::get) {
    api_error e(status::method_not_allowed, "method_not_allowed", "only GET is allowed here");
    e.allow = "GET";
    throw e;
  }
  if (seg.size() == 1) return wearers(req, query, now_s);
  const auto* w = find_wearer(wearers_, seg[1]);
  if (!w) throw api_error(status::not_found, "not_found", "no wearer with id \"" + std::string(seg[1]) + "\"");
  const auto what = seg.size() == 3 ? std::string(seg[2])
                    : seg.size() == 4 ? std::string(seg[2]) + "/" + std::string(seg[3])
                                      : std::string();
  response res;
  if (what == "status") res = status(req, *w, query, now_s);
  else if (what == "episodes") res = episodes(req, *w, query, now_s);
  else if (what == "gaps") res = gaps(req, *w, query, now_s);
  else if (what == "summaries/daily") res = summaries(req, *w, query, now_s);
  else throw api_error(status::not_found, "not_found", "no such resource of a wearer");
  gate_.record_access(who, what, w->id, remote_address, now_s);
  return res;
}

response wearer_routes::wearers(const request& req, std::string_view query, double now_s) {
  query_params(query).allow_only({});
  json list = json::array();
  for (const auto& w : wearers_) {
    const auto s = w.status->snapshot(now_s);
    json j = {{"id", w.id},   {"name", w.name}, {"group", w.group}, {"tz", w.tz.name()},
              {"link", to_string(s.link)}, {"state", nullptr}, {"last_sample_t_s", nullptr}, {"last_sample", nullptr}};
    if (s.current) {
      j["state"] = state_name(s.current->sample.st);
      j["last_sample_t_s"] = s.current->sample.t_s;
      j["last_sample"] = iso_local(s.current->sample.t_s, w.tz);
    }
    list.push_back(std::move(j));
  }
  return json_response(req, {{"wearers", std::move(list)}});
}

response wearer_routes::status(const request& req, const wearer_view& w, std::string_view query, double now_s) {
  query_params(query).allow_only({});
  const auto s = w.status->snapshot(now_s);
  json current = nullptr;
  if (s.current) {
    const auto& c = *s.current;
    current = {{"state", state_name(c.sample.st)},
               {"probability", c.sample.confidence},
               {"walking_probability", c.walking_probability},
               {"t_s", c.sample.t_s},
               {"time", iso_local(c.sample.t_s, w.tz)},
               {"age_s", now_s - c.sample.t_s}};
  }
  json open = nullptr;
  if (s.open_episode) {
    const auto& e = *s.open_episode;
    open = {{"state", state_name(e.st)},
            {"start_t_s", e.start_t_s},
            {"start", iso_local(e.start_t_s, w.tz)},
            {"duration_s", std::max(0.0, (s.current ? s.current->sample.t_s : now_s) - e.start_t_s)}};
  }
  return json_response(req, {{"wearer_id", w.id},
                             {"link", link_json(s)},
                             {"method", s.method},
                             {"lag_s", w.lag_s},
                             {"samples", s.samples},
                             {"current", std::move(current)},
                             {"episode_in_progress", std::move(open)},
                             {"uptime_s", s.uptime_s},
                             {"version", version_}});
}

response wearer_routes::episodes(const request& req, const wearer_view& w, std::string_view query, double now_s) {
  const query_params q(query);
  q.allow_only({"from", "to", "state", "limit", "cursor", "format"});
  db::episode_page_query page;
  page.to_t_s = instant_param(q, "to", w.tz, now_s + 1, true);
  page.from_t_s = instant_param(q, "from", w.tz, page.to_t_s - 86400, false);
  if (page.from_t_s >= page.to_t_s) throw bad_parameter("from", "must be before to");
  page.state = state_param(q);
  std::size_t limit = 100;
  if (const auto l = q.get("limit")) {
    char* end = nullptr;
    const long v = std::strtol(l->c_str(), &end, 10);
    if (l->empty() || *end != '\0' || v < 1 || v > static_cast<long>(max_episode_limit))
      throw bad_parameter("limit", "expected an integer from 1 to 1000, got \"" + *l + "\"");
    limit = static_cast<std::size_t>(v);
  }
  if (const auto c = q.get("cursor")) {
    page.before_start_t_s = parse_cursor(*c);
    if (!page.before_start_t_s) throw bad_parameter("cursor", "not a cursor this server gave out");
  }
  const auto format = format_of(req, q, false);
  const auto result = read_store(w, [&](db::store_reader& r) { return list_episodes(r, page, limit); });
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
  const auto gaps = read_store(w, [&](db::store_reader& r) { return r.gaps(from, to); });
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
  auto json_answer = [&](std::string body) {
    auto res = make_response(req, status::ok, std::move(body), "application/json");
    res.set(beast_http::field::cache_control, "no-store");
    return res;
  };
  if (format == export_format::as_json)
    if (const auto cached = summaries_cache_.find(cache_key, now_s)) return json_answer(*cached);
  const auto days = read_store(w, [&](db::store_reader& r) { return r.summaries(first, last); });
  const auto ew = export_of(w);
  if (format == export_format::csv) {
    auto res = make_response(req, status::ok, summaries_csv(ew, days, today_text), "text/csv; charset=utf-8");
    res.set(beast_http::field::cache_control, "no-store");
    res.set(beast_http::field::content_disposition, "attachment; filename=\"insoled-" + w.id + "-daily-" +
                                                        core::to_string(first) + "-" + core::to_string(last) + ".csv\"");
    return res;
  }
  if (format == export_format::fhir) {
    auto res = make_response(req, status::ok, json_text(summaries_fhir(ew, days, today_text, now_s)),
                             "application/fhir+json");
    res.set(beast_http::field::cache_control, "no-store");
    return res;
  }
  auto text = std::make_shared<const std::string>(summaries_json_text(ew, days, today_text));
  summaries_cache_.put(cache_key, text, now_s);
  return json_answer(*text);
}

}  // namespace insoled::server::http
