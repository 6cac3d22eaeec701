// REST API v1 against a real server and a real SQLite file (docs/api.md).
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/server/http/http_test_support.hpp"

using namespace insoled;
using nlohmann::json;
using test::get;
using bverb = boost::beast::http::verb;

namespace {

const std::string base = "/api/v1/wearers/" + test::wearer_id;

json body_of(const test::http_reply& r) { return json::parse(r.body); }

void expect_error(const test::http_reply& r, unsigned status, const std::string& mentions = {}) {
  EXPECT_EQ(r.status, status) << r.body;
  const auto j = json::parse(r.body, nullptr, false);
  ASSERT_TRUE(j.is_object()) << r.body;
  EXPECT_TRUE(j.contains("error") && j["error"].is_string()) << r.body;
  ASSERT_TRUE(j.contains("detail") && j["detail"].is_string()) << r.body;
  if (!mentions.empty()) {
    EXPECT_NE(j["detail"].get<std::string>().find(mentions), std::string::npos) << r.body;
  }
  EXPECT_EQ(r.header("content-type"), "application/json");
}

std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::vector<std::string> row;
    std::string cell;
    std::istringstream cells(line);
    while (std::getline(cells, cell, ',')) row.push_back(cell);
    if (!line.empty() && line.back() == ',') row.emplace_back();  // a last field that is empty
    rows.push_back(row);
  }
  return rows;
}

class api : public ::testing::Test {
 protected:
  test::http_fixture server;
};

}  // namespace

TEST_F(api, health_needs_no_authentication) {
  const auto r = get(server.port(), "/api/v1/health", "");
  ASSERT_EQ(r.status, 200u);
  EXPECT_EQ(body_of(r)["status"], "ok");
  EXPECT_EQ(body_of(r)["version"], "test-version");
}

TEST_F(api, every_response_carries_the_security_headers) {
  for (const auto& target : {std::string("/api/v1/health"), base + "/status", std::string("/"), std::string("/nope")}) {
    const auto r = get(server.port(), target, "");
    EXPECT_NE(r.header("content-security-policy").find("frame-ancestors 'none'"), std::string::npos) << target;
    EXPECT_EQ(r.header("content-security-policy").find("unsafe-inline"), std::string::npos) << target;
    EXPECT_EQ(r.header("x-content-type-options"), "nosniff") << target;
    EXPECT_EQ(r.header("referrer-policy"), "no-referrer") << target;
  }
}

TEST_F(api, every_wearer_route_refuses_without_or_with_a_forged_token) {
  for (const auto& t : {std::string("/api/v1/wearers"), base + "/status", base + "/episodes", base + "/gaps",
                        base + "/summaries/daily", std::string("/api/v1/session")}) {
    expect_error(get(server.port(), t, ""), 401);
    expect_error(get(server.port(), t, "forged-token"), 401);
  }
  auto r = test::fetch(server.port(), bverb::get, base + "/status", {{"Cookie", "insoled_session=forged"}});
  expect_error(r, 401);
}

TEST_F(api, wearers_lists_the_one_wearer) {
  const auto j = body_of(get(server.port(), "/api/v1/wearers"));
  ASSERT_EQ(j["wearers"].size(), 1u);
  EXPECT_EQ(j["wearers"][0]["id"], test::wearer_id);
  EXPECT_EQ(j["wearers"][0]["name"], "Test Wearer");
  EXPECT_EQ(j["wearers"][0]["tz"], "UTC");
  EXPECT_EQ(j["wearers"][0]["group"], "patient");
  EXPECT_EQ(j["wearers"][0]["link"], "connecting");
}

TEST_F(api, status_reports_link_counters_lag_and_version) {
  const auto r = get(server.port(), base + "/status");
  ASSERT_EQ(r.status, 200u) << r.body;
  const auto j = body_of(r);
  EXPECT_EQ(j["wearer_id"], test::wearer_id);
  EXPECT_EQ(j["link"]["state"], "connecting");
  EXPECT_EQ(j["link"]["source"], "test source");
  EXPECT_TRUE(j["link"]["counters"].contains("crc_errors"));
  EXPECT_TRUE(j["link"]["counters"].contains("lost_samples"));
  EXPECT_DOUBLE_EQ(j["lag_s"].get<double>(), 0.69);
  EXPECT_DOUBLE_EQ(j["max_lag_s"].get<double>(), 2.79);
  EXPECT_EQ(j["method"], "ann");
  EXPECT_EQ(j["version"], "test-version");
  EXPECT_TRUE(j["current"].is_null());
}

TEST_F(api, unknown_wearer_is_404_and_unknown_route_is_404) {
  expect_error(get(server.port(), "/api/v1/wearers/nobody/status"), 404, "nobody");
  expect_error(get(server.port(), base + "/nothing"), 404);
  expect_error(get(server.port(), "/api/v2/health", ""), 404);
}

TEST_F(api, wrong_method_is_405_with_allow) {
  auto r = test::fetch(server.port(), bverb::post, base + "/status",
                       {{"Authorization", "Bearer " + test::clinician_token}}, "{}");
  expect_error(r, 405);
  EXPECT_EQ(r.header("allow"), "GET");
  r = test::fetch(server.port(), bverb::put, "/api/v1/health", {});
  expect_error(r, 405);
  EXPECT_EQ(r.header("allow"), "GET");
}

TEST_F(api, summaries_default_to_the_last_30_days_with_today_partial) {
  const auto r = get(server.port(), base + "/summaries/daily");
  ASSERT_EQ(r.status, 200u) << r.body;
  const auto j = body_of(r);
  EXPECT_EQ(j["wearer_id"], test::wearer_id);
  ASSERT_EQ(j["days"].size(), 30u);
  const auto& last = j["days"][29];
  EXPECT_EQ(last["partial"], true);
  EXPECT_EQ(j["days"][0]["partial"], false);
  for (const char* k : {"date", "tz", "coverage_s", "valid", "walking_s", "standing_s", "off_feet_s", "walking_bouts",
                        "bouts_lt10s", "bouts_10_30s", "bouts_30_60s", "bouts_ge60s", "bout_median_s", "bout_p90_s",
                        "bout_longest_s", "steps", "cadence_spm", "sit_to_stand", "walking_min_by_hour"})
    EXPECT_TRUE(last.contains(k)) << k;
  EXPECT_EQ(last["walking_min_by_hour"].size(), 24u);
  EXPECT_EQ(last["steps"], 5290);
  EXPECT_EQ(server.gate().accesses().back(), "ann summaries/daily " + test::wearer_id);
}

TEST_F(api, summaries_take_a_date_range) {
  const auto today = core::time_zone::utc().local_date(server.data().today_start_t_s);
  const auto from = core::to_string(core::civil_from_days(core::days_from_civil(today) - 2));
  const auto j = body_of(get(server.port(), base + "/summaries/daily?from=" + from + "&to=" + core::to_string(today)));
  ASSERT_EQ(j["days"].size(), 3u);
  EXPECT_EQ(j["days"][0]["date"], from);
}

TEST_F(api, summaries_csv_parses_back_with_24_hour_columns) {
  const auto r = get(server.port(), base + "/summaries/daily?format=csv");
  ASSERT_EQ(r.status, 200u);
  EXPECT_EQ(r.header("content-type"), "text/csv; charset=utf-8");
  EXPECT_NE(r.header("content-disposition").find("attachment; filename=\"insoled-" + test::wearer_id),
            std::string::npos);
  const auto rows = parse_csv(r.body);
  ASSERT_EQ(rows.size(), 31u);
  const auto& head = rows[0];
  EXPECT_EQ(head[0], "wearer_id");
  EXPECT_EQ(head[1], "date");
  EXPECT_EQ(head[2], "tz");
  ASSERT_EQ(head.size(), 20u + 24u);
  EXPECT_EQ(head[20], "walking_min_h00");
  EXPECT_EQ(head[43], "walking_min_h23");
  const auto json_days = body_of(get(server.port(), base + "/summaries/daily"))["days"];
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), head.size());
    EXPECT_EQ(rows[i][0], test::wearer_id);
    EXPECT_EQ(rows[i][2], "UTC");
    const auto& d = json_days[i - 1];
    EXPECT_EQ(rows[i][1], d["date"]);
    EXPECT_EQ(std::stod(rows[i][6]), d["walking_s"].get<double>());
    EXPECT_EQ(std::stol(rows[i][17]), d["steps"].get<long>());
    EXPECT_EQ(std::stod(rows[i][20 + 8]), d["walking_min_by_hour"][8].get<double>());
  }
  // The Accept header asks for the same.
  auto a = test::fetch(server.port(), bverb::get, base + "/summaries/daily",
                       {{"Authorization", "Bearer " + test::clinician_token}, {"Accept", "text/csv"}});
  EXPECT_EQ(a.body, r.body);
}

TEST_F(api, summaries_fhir_is_an_r4_collection_bundle_of_observations) {
  const auto r = get(server.port(), base + "/summaries/daily?format=fhir");
  ASSERT_EQ(r.status, 200u) << r.body;
  EXPECT_EQ(r.header("content-type"), "application/fhir+json");
  const auto b = body_of(r);
  EXPECT_EQ(b["resourceType"], "Bundle");
  EXPECT_EQ(b["type"], "collection");
  ASSERT_TRUE(b["timestamp"].is_string());
  ASSERT_EQ(b["entry"].size(), 30u * 5);
  std::set<std::string> ids;
  int steps = 0;
  for (const auto& e : b["entry"]) {
    const auto& o = e["resource"];
    ASSERT_TRUE(e["fullUrl"].is_string());
    EXPECT_EQ(o["resourceType"], "Observation");
    EXPECT_TRUE(ids.insert(o["id"].get<std::string>()).second);
    EXPECT_TRUE(o["status"] == "final" || o["status"] == "preliminary");
    ASSERT_TRUE(o["code"]["coding"].is_array());
    const auto& coding = o["code"]["coding"][0];
    EXPECT_TRUE(coding["system"].is_string() && coding["code"].is_string());
    if (coding["system"] == "http://loinc.org") {
      EXPECT_EQ(coding["code"], "41950-7");
      EXPECT_EQ(o["valueQuantity"]["code"], "/d");
      ++steps;
    } else {
      EXPECT_EQ(coding["system"], "https://github.com/insoled/insoled/fhir/CodeSystem/activity");
    }
    EXPECT_EQ(o["valueQuantity"]["system"], "http://unitsofmeasure.org");
    EXPECT_TRUE(o["valueQuantity"]["value"].is_number());
    EXPECT_EQ(o["subject"]["identifier"]["value"], test::wearer_id);
    EXPECT_EQ(o["device"]["identifier"]["value"], test::wearer_id);
    const auto start = o["effectivePeriod"]["start"].get<std::string>();
    EXPECT_EQ(start.substr(10), "T00:00:00.000+00:00");
    EXPECT_EQ(o["effectivePeriod"]["end"].get<std::string>().substr(10), "T00:00:00.000+00:00");
  }
  EXPECT_EQ(steps, 30);
  const auto last = b["entry"][29 * 5]["resource"];
  EXPECT_EQ(last["status"], "preliminary");  // today
}

TEST_F(api, summaries_refuse_bad_parameters_naming_them) {
  expect_error(get(server.port(), base + "/summaries/daily?from=2026-02-30"), 400, "from");
  expect_error(get(server.port(), base + "/summaries/daily?to=yesterday"), 400, "to");
  expect_error(get(server.port(), base + "/summaries/daily?from=2026-03-02&to=2026-03-01"), 400, "from");
  expect_error(get(server.port(), base + "/summaries/daily?format=xml"), 400, "format");
  expect_error(get(server.port(), base + "/summaries/daily?fromm=2026-03-01"), 400, "fromm");
  expect_error(get(server.port(), base + "/summaries/daily?from=2026-03-01&from=2026-03-02"), 400, "from");
  expect_error(get(server.port(), base + "/summaries/daily?from=%zz"), 400, "query");
  expect_error(get(server.port(), base + "/summaries/daily?from=1900-01-01&to=2026-01-01"), 400, "days");
}

TEST_F(api, episodes_page_newest_first_with_the_one_in_progress_first) {
  std::vector<json> all;
  std::string cursor;
  int pages = 0;
  do {
    const auto r =
        get(server.port(), base + "/episodes?from=2000-01-01&limit=100" + (cursor.empty() ? "" : "&cursor=" + cursor));
    ASSERT_EQ(r.status, 200u) << r.body;
    const auto j = body_of(r);
    EXPECT_LE(j["episodes"].size(), 100u);
    for (const auto& e : j["episodes"]) all.push_back(e);
    cursor = j["next_cursor"].is_null() ? "" : j["next_cursor"].get<std::string>();
    ++pages;
  } while (!cursor.empty() && pages < 10);
  ASSERT_EQ(all.size(), static_cast<std::size_t>(server.data().episodes + 1));
  EXPECT_EQ(pages, 3);
  EXPECT_EQ(all[0]["in_progress"], true);
  EXPECT_EQ(all[0]["state"], "walking");
  for (std::size_t i = 1; i < all.size(); ++i) {
    EXPECT_EQ(all[i]["in_progress"], false);
    EXPECT_LT(all[i]["start_t_s"].get<double>(), all[i - 1]["start_t_s"].get<double>()) << i;
    EXPECT_TRUE(all[i]["start"].is_string());
  }
}

TEST_F(api, episodes_filter_by_state_and_time) {
  const auto j = body_of(get(server.port(), base + "/episodes?from=2000-01-01&state=standing&limit=1000"));
  ASSERT_EQ(j["episodes"].size(), 125u);
  for (const auto& e : j["episodes"]) EXPECT_EQ(e["state"], "standing");
  EXPECT_TRUE(j["next_cursor"].is_null());
  const auto narrow =
      body_of(get(server.port(), base + "/episodes?from=2000-01-01T00:00:00Z&to=2000-01-02T00:00:00%2B01:00"));
  EXPECT_TRUE(narrow["episodes"].empty());
  const auto csv = get(server.port(), base + "/episodes?from=2000-01-01&limit=5&format=csv");
  ASSERT_EQ(csv.status, 200u);
  const auto rows = parse_csv(csv.body);
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(rows[0][0], "wearer_id");
  EXPECT_EQ(rows[1][0], test::wearer_id);
  ASSERT_EQ(rows[0].size(), 17u);
  ASSERT_EQ(rows[1].size(), 17u);
  EXPECT_EQ(rows[0][14], "in_progress");
  EXPECT_EQ(rows[1][14], "true");  // in progress
  EXPECT_EQ(rows[0][15], "data_quality");
  EXPECT_EQ(rows[1][15], "ok");
  EXPECT_EQ(rows[0][16], "faulty_sensors");
  EXPECT_EQ(rows[1][16], "");
}

TEST_F(api, episodes_refuse_bad_parameters_naming_them) {
  expect_error(get(server.port(), base + "/episodes?limit=0"), 400, "limit");
  expect_error(get(server.port(), base + "/episodes?limit=1001"), 400, "limit");
  expect_error(get(server.port(), base + "/episodes?limit=ten"), 400, "limit");
  expect_error(get(server.port(), base + "/episodes?state=running"), 400, "state");
  expect_error(get(server.port(), base + "/episodes?cursor=abc"), 400, "cursor");
  expect_error(get(server.port(), base + "/episodes?from=2026-12-16T10:00:00"), 400, "from");  // no offset
  expect_error(get(server.port(), base + "/episodes?from=2026-12-16T25:00:00Z"), 400, "from");
  expect_error(get(server.port(), base + "/episodes?from=2026-12-17&to=2026-12-16"), 400, "from");
}

TEST_F(api, gaps_in_a_range) {
  const auto j = body_of(get(server.port(), base + "/gaps?from=2000-01-01"));
  ASSERT_EQ(j["gaps"].size(), 2u);
  EXPECT_NEAR(j["gaps"][0]["duration_s"].get<double>(), 120, 1e-6);
  const auto recent = body_of(get(server.port(), base + "/gaps"));  // the last 24 h
  EXPECT_EQ(recent["gaps"].size(), 1u);
}

TEST_F(api, session_login_sets_a_strict_http_only_cookie_and_checks_csrf) {
  const std::string origin = "http://127.0.0.1:" + std::to_string(server.port());
  // Wrong password, and a missing Origin.
  auto r = test::fetch(server.port(), bverb::post, "/api/v1/session",
                       {{"Origin", origin}, {"Content-Type", "application/json"}}, R"({"user":"ann","password":"no"})");
  expect_error(r, 401);
  r = test::fetch(server.port(), bverb::post, "/api/v1/session", {{"Content-Type", "application/json"}},
                  R"({"user":"ann","password":"ann-password"})");
  expect_error(r, 403, "Origin");
  r = test::fetch(server.port(), bverb::post, "/api/v1/session",
                  {{"Origin", origin}, {"Content-Type", "application/json"}},
                  R"({"user":"ann","password":"ann-password"})");
  ASSERT_EQ(r.status, 200u) << r.body;
  const auto cookie = r.header("set-cookie");
  EXPECT_NE(cookie.find("HttpOnly"), std::string::npos);
  EXPECT_NE(cookie.find("SameSite=Strict"), std::string::npos);
  const auto session = cookie.substr(0, cookie.find(';'));
  const auto csrf = body_of(r)["csrf_token"].get<std::string>();
  // The cookie reads.
  r = test::fetch(server.port(), bverb::get, "/api/v1/session", {{"Cookie", session}});
  ASSERT_EQ(r.status, 200u);
  EXPECT_EQ(body_of(r)["user"], "ann");
  EXPECT_EQ(body_of(r)["role"], "clinician");
  EXPECT_EQ(test::fetch(server.port(), bverb::get, base + "/status", {{"Cookie", session}}).status, 200u);
  // Logout needs Origin and the CSRF token.
  expect_error(test::fetch(server.port(), bverb::delete_, "/api/v1/session", {{"Cookie", session}, {"Origin", origin}}),
               403, "CSRF");
  expect_error(test::fetch(server.port(), bverb::delete_, "/api/v1/session",
                           {{"Cookie", session}, {"Origin", "http://evil.example"}, {"X-CSRF-Token", csrf}}),
               403, "Origin");
  r = test::fetch(server.port(), bverb::delete_, "/api/v1/session",
                  {{"Cookie", session}, {"Origin", origin}, {"X-CSRF-Token", csrf}});
  ASSERT_EQ(r.status, 200u) << r.body;
  EXPECT_NE(r.header("set-cookie").find("Max-Age=0"), std::string::npos);
  expect_error(test::fetch(server.port(), bverb::get, base + "/status", {{"Cookie", session}}), 401);
}

TEST_F(api, failed_logins_are_rate_limited_with_retry_after) {
  const std::string origin = "http://127.0.0.1:" + std::to_string(server.port());
  test::http_reply r;
  for (int i = 0; i < 6; ++i)
    r = test::fetch(server.port(), bverb::post, "/api/v1/session",
                    {{"Origin", origin}, {"Content-Type", "application/json"}}, R"({"user":"ann","password":"guess"})");
  expect_error(r, 429);
  EXPECT_EQ(r.header("retry-after"), "30");
  expect_error(test::fetch(server.port(), bverb::post, "/api/v1/session",
                           {{"Origin", origin}, {"Content-Type", "application/json"}}, "not json"),
               400, "body");
}

// Every refusal of a malformed login, word for word (docs/api.md): the checks' order (Origin, then
// Content-Type, then the body's fields) and their answers, whichever thread parses the body.
TEST_F(api, malformed_logins_get_their_exact_400) {
  const std::string origin = "http://127.0.0.1:" + std::to_string(server.port());
  const std::map<std::string, std::string> as_json{{"Origin", origin}, {"Content-Type", "application/json"}};
  const auto login = [&](const std::map<std::string, std::string>& headers, const std::string& body) {
    const auto r = test::fetch(server.port(), bverb::post, "/api/v1/session", headers, body);
    const auto j = json::parse(r.body, nullptr, false);
    return std::to_string(r.status) + " " +
           (j.is_object() ? j.value("error", "?") + ": " + j.value("detail", "?") : r.body);
  };
  EXPECT_EQ(login(as_json, "not json"), "400 bad_parameter: body: must be a JSON object");
  EXPECT_EQ(login(as_json, R"(["ann","ann-password"])"), "400 bad_parameter: body: must be a JSON object");
  EXPECT_EQ(login(as_json, R"({"password":"ann-password"})"), "400 bad_parameter: user: must be a string");
  EXPECT_EQ(login(as_json, R"({"user":7,"password":"ann-password"})"), "400 bad_parameter: user: must be a string");
  EXPECT_EQ(login(as_json, R"({"user":"ann"})"), "400 bad_parameter: password: must be a string");
  EXPECT_EQ(login(as_json, R"({"user":"ann","password":null})"), "400 bad_parameter: password: must be a string");
  EXPECT_EQ(login({{"Origin", origin}, {"Content-Type", "text/plain"}}, R"({"user":"ann","password":"ann-password"})"),
            "400 bad_parameter: Content-Type: must be application/json");
  EXPECT_EQ(login({{"Content-Type", "application/json"}}, "not json").substr(0, 14), "403 bad_origin");
  EXPECT_EQ(login(as_json, R"({"user":"ann","password":"no"})"), "401 bad_credentials: unknown user or wrong password");
  EXPECT_EQ(login(as_json, R"({"user":"ann","password":"ann-password","extra":1})").substr(0, 3), "200");
}

TEST_F(api, admin_routes_need_an_admin) {
  for (const char* t : {"/api/v1/users", "/api/v1/tokens", "/api/v1/audit"}) {
    expect_error(get(server.port(), t), 403);
    EXPECT_NE(get(server.port(), t, test::admin_token).status, 403u);
  }
}

TEST(api_limits, requests_per_token_beyond_the_rate_get_429_with_retry_after) {
  auto cfg = test::http_fixture::default_config();
  cfg.requests_per_s_per_token = 1;  // a burst of 4
  test::http_fixture server(cfg, 4);
  test::http_reply r;
  int ok = 0;
  for (int i = 0; i < 8; ++i) {
    r = get(server.port(), "/api/v1/wearers");
    ok += r.status == 200;
  }
  EXPECT_LE(ok, 5);
  expect_error(r, 429);
  EXPECT_FALSE(r.header("retry-after").empty());
  EXPECT_EQ(get(server.port(), "/api/v1/wearers", test::admin_token).status, 200u);  // another token
}

TEST(api_limits, an_unreadable_store_is_503) {
  test::http_fixture server(test::http_fixture::default_config(), 4);
  // No request has opened a reader yet: the file becomes something that is not a database.
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(server.db_path() + suffix);
  server.dir().write("insoled.db", std::string(8192, 'x'));
  const auto r = get(server.port(), base + "/summaries/daily");
  expect_error(r, 503, "store");
  EXPECT_FALSE(r.header("retry-after").empty());
}

TEST(api_limits, a_daemon_without_storage_answers_503_for_stored_data) {
  test::http_fixture server(test::http_fixture::default_config(), 0, false);
  expect_error(get(server.port(), base + "/episodes"), 503);
  EXPECT_EQ(get(server.port(), base + "/status").status, 200u);
}

TEST_F(api, oversized_requests_get_414_431_and_413) {
  expect_error(get(server.port(), base + "/episodes?x=" + std::string(3000, 'a')), 414);
  const auto r431 = test::raw_exchange(
      server.port(), "GET /api/v1/health HTTP/1.1\r\nHost: x\r\nX-Big: " + std::string(10000, 'b') + "\r\n\r\n");
  EXPECT_EQ(r431.substr(0, 12), "HTTP/1.1 431") << r431.substr(0, 100);
  const auto r413 =
      test::raw_exchange(server.port(), "POST /api/v1/session HTTP/1.1\r\nHost: x\r\nContent-Length: 100000\r\n\r\n" +
                                            std::string(100000, 'c'));
  EXPECT_EQ(r413.substr(0, 12), "HTTP/1.1 413") << r413.substr(0, 100);
  const auto bad = test::raw_exchange(server.port(), "BLAH\r\n\r\n");
  EXPECT_EQ(bad.substr(0, 12), "HTTP/1.1 400") << bad.substr(0, 100);
}
