// The hub's REST API over a real PostgreSQL: ingest (idempotent, bounded, device tokens only),
// who sees whom (a clinician, a stranger clinician, an admin and a device token against every
// endpoint), the wearers list at hub scale (paging, sorting, the week's walking).
#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/daily/time_zone.hpp"
#include "db/postgres/hub_records.hpp"
#include "db/time_zone_file.hpp"
#include "server/base/host_clock.hpp"
#include "server/http/wearer_store.hpp"
#include "server/hub/hub_admin.hpp"
#include "server/records/activity_json.hpp"
#include "tests/server/http/http_test_support.hpp"
#include "tests/server/hub/hub_fixture.hpp"
#include "tests/support/test_episode.hpp"

namespace insoled::test {
namespace {

using nlohmann::json;
namespace bhttp = boost::beast::http;

json body_of(const http_reply& r) { return json::parse(r.body, nullptr, false); }

http_reply post_ingest(std::uint16_t port, const std::string& token, const json& body) {
  return fetch(port, bhttp::verb::post, "/api/v1/ingest",
               {{"Authorization", "Bearer " + token}, {"Content-Type", "application/json"}}, body.dump());
}

core::episode ep(core::state s, double start, double end, long steps) {
  return ::insoled::test::test_episode(s, start, end, steps, 0.75);
}

core::daily_summary day_of(const std::string& date, const std::string& tz, double walking_s, bool valid = true) {
  core::daily_summary d;
  d.date = date;
  d.tz = tz;
  d.coverage_s = valid ? 40000 : 3600;
  d.valid = valid;
  d.walking_s = walking_s;
  d.standing_s = 1000;
  d.off_feet_s = d.coverage_s - walking_s - 1000;
  d.steps = static_cast<long>(walking_s * 1.7);
  d.walking_bouts = 10;
  d.walking_min_by_hour[9] = walking_s / 120;
  d.walking_min_by_hour[15] = walking_s / 120;
  return d;
}

std::string date_ago(const std::string& tz_name, int days) {
  const auto tz = tz_name == "UTC" ? core::time_zone::utc() : db::load_time_zone(tz_name);
  const auto today = tz.local_date(server::host_now_s());
  return core::to_string(core::civil_from_days(core::days_from_civil(today) - days));
}

class hub_api : public ::testing::Test {
 protected:
  hub_fixture hub;
  double now = server::host_now_s();

  // Episodes of the last hour and 14 days of summaries for w-a and w-b.
  void fill() {
    for (const auto* w : {"w-a", "w-b"}) {
      json items = json::array();
      std::int64_t id = 1;
      for (int i = 0; i < 20; ++i)
        items.push_back({{"id", id++},
                         {"episode", server::records::episode_json(
                                         ep(i % 2 ? core::state::walking : core::state::standing, now - 3600 + 60.0 * i,
                                            now - 3600 + 60.0 * i + 60, i % 2 ? 90 : 0))}});
      items.push_back({{"id", id++}, {"gap", server::records::gap_json({now - 100, now - 90})}});
      // The wearers' zones are Berlin and UTC; each day is dated d days before the wearer's own
      // local today (from 23:00 UTC Berlin is a day ahead of UTC, and the hub's week and baseline
      // are the wearer's local days).
      const std::string zone = std::string(w) == "w-a" ? "Europe/Berlin" : "UTC";
      for (int d = 0; d < 14; ++d)
        items.push_back({{"id", id++},
                         {"summary", server::records::day_json(day_of(
                                         date_ago(zone, d), zone, (zone == "UTC" ? 3000.0 : 1000.0) + 100.0 * d))}});
      const auto r = post_ingest(
          hub.port(), hub.device_token[w],
          {{"sent_t_s", now},
           {"items", items},
           {"in_progress", server::records::episode_json(ep(core::state::walking, now - 30, now - 1, 40))},
           {"status", {{"link", {{"state", "up"}}}, {"current", {{"state", "walking"}, {"t_s", now - 1}}}}}});
      ASSERT_EQ(r.status, 200u) << r.body;
      ASSERT_EQ(body_of(r)["stored"].size(), items.size());
    }
  }
};

TEST_F(hub_api, ingest_answers_the_ids_it_stored_and_retries_never_duplicate) {
  json items = {{{"id", 7}, {"episode", server::records::episode_json(ep(core::state::walking, 1000.25, 1030.5, 30))}},
                {{"id", 8}, {"gap", server::records::gap_json({1030.5, 1040})}},
                {{"id", 9}, {"summary", server::records::day_json(day_of("2026-12-01", "Europe/Berlin", 1234.5))}}};
  for (int i = 0; i < 3; ++i) {
    const auto r = post_ingest(hub.port(), hub.device_token["w-a"], {{"items", items}});
    ASSERT_EQ(r.status, 200u) << r.body;
    const auto j = body_of(r);
    EXPECT_EQ(j["stored"], json({7, 8, 9}));
    EXPECT_TRUE(j["rejected"].empty());
    EXPECT_EQ(j["wearer_id"], "w-a");
  }
  auto counts = hub.pool().with([](db::pg::connection& c) { return db::pg::count_record(c, "w-a"); });
  EXPECT_EQ(counts.episodes, 1);
  EXPECT_EQ(counts.gaps, 1);
  EXPECT_EQ(counts.summaries, 1);
  // A correction overwrites.
  items[0]["episode"]["end_t_s"] = 1031.0;
  items[0]["episode"]["steps"] = 31;
  ASSERT_EQ(post_ingest(hub.port(), hub.device_token["w-a"], {{"items", {items[0]}}}).status, 200u);
  const auto e = hub.pool().with([](db::pg::connection& c) {
    db::pg::episode_range q;
    q.to_t_s = 1e12;
    return db::pg::get_episodes(c, "w-a", q);
  });
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].end_t_s, 1031.0);
  EXPECT_EQ(e[0].steps, 31);
  EXPECT_EQ(e[0].start_t_s, 1000.25);
}

TEST_F(hub_api, malformed_items_are_rejected_by_id_and_the_rest_stored) {
  auto bad = server::records::episode_json(ep(core::state::walking, 2000, 1990, 3));  // ends before it starts
  auto odd = server::records::day_json(day_of("2026-12-02", "UTC", 100));
  odd["walking_min_by_hour"] = json::array({1, 2});
  const json items = {{{"id", 1}, {"episode", bad}},
                      {{"id", 2}, {"episode", server::records::episode_json(ep(core::state::standing, 3000, 3010, 0))}},
                      {{"id", 3}, {"summary", odd}},
                      {{"id", 4}, {"nonsense", 1}}};
  const auto r = post_ingest(hub.port(), hub.device_token["w-b"], {{"items", items}});
  ASSERT_EQ(r.status, 200u) << r.body;
  const auto j = body_of(r);
  EXPECT_EQ(j["stored"], json({2}));
  ASSERT_EQ(j["rejected"].size(), 3u);
  EXPECT_EQ(j["rejected"][0]["id"], 1);
  EXPECT_NE(j["rejected"][0]["error"].get<std::string>().find("end_t_s"), std::string::npos);
  EXPECT_NE(j["rejected"][1]["error"].get<std::string>().find("walking_min_by_hour"), std::string::npos);
}

TEST_F(hub_api, ingest_is_bounded_and_for_device_tokens_only) {
  json many = json::array();
  for (int i = 0; i < 5001; ++i)
    many.push_back({{"id", i}, {"gap", server::records::gap_json({i * 10.0, i * 10.0 + 1})}});
  EXPECT_EQ(post_ingest(hub.port(), hub.device_token["w-a"], {{"items", many}}).status, 413u);
  EXPECT_EQ(
      fetch(hub.port(), bhttp::verb::post, "/api/v1/ingest",
            {{"Authorization", "Bearer " + hub.device_token["w-a"]}, {"Content-Type", "application/json"}}, "{not json")
          .status,
      400u);
  EXPECT_EQ(fetch(hub.port(), bhttp::verb::post, "/api/v1/ingest",
                  {{"Authorization", "Bearer " + hub.device_token["w-a"]}, {"Content-Type", "text/plain"}}, "{}")
                .status,
            400u);
  EXPECT_EQ(fetch(hub.port(), bhttp::verb::post, "/api/v1/ingest", {{"Content-Type", "application/json"}}, "{}").status,
            401u);
  EXPECT_EQ(post_ingest(hub.port(), "insoled_dev_forged0000000000000000000000000000000", json::object()).status, 401u);
  EXPECT_EQ(post_ingest(hub.port(), hub.clinician_token, json::object()).status, 403u);
  EXPECT_EQ(post_ingest(hub.port(), hub.admin_token, json::object()).status, 403u);
  const auto r =
      fetch(hub.port(), bhttp::verb::get, "/api/v1/ingest", {{"Authorization", "Bearer " + hub.device_token["w-a"]}});
  EXPECT_EQ(r.status, 405u);
  EXPECT_EQ(r.header("allow"), "POST");
}

// An API token is "insoled_" and 43 random characters, so about one in 64^4 begins
// "insoled_dev_" like a device token: it is still the user's token, not refused.
TEST_F(hub_api, an_api_token_that_looks_like_a_device_token_is_still_its_users) {
  const std::string token = "insoled_dev_" + std::string(39, 'Q');  // "insoled_" and 43 characters
  hub.pool().with([&](db::pg::connection& c) {
    db::pg::add_api_token(c, db::pg::find_user(c, "dr")->id, server::hub::secret_hash32(token), now, std::nullopt);
    return 0;
  });
  EXPECT_EQ(get(hub.port(), "/api/v1/wearers/w-a/summaries/daily", token).status, 200u);
  EXPECT_EQ(get(hub.port(), "/api/v1/wearers/w-b/summaries/daily", token).status, 404u);  // dr follows w-a only
  EXPECT_EQ(post_ingest(hub.port(), token, json::object()).status, 403u);                 // no device token
}

TEST_F(hub_api, a_device_token_writes_its_own_wearer_only_and_a_revoked_one_nothing) {
  // The body may name any wearer: the token decides.
  const json batch = {
      {"wearer_id", "w-c"},
      {"items", {{{"id", 1}, {"episode", server::records::episode_json(ep(core::state::walking, 500, 520, 20))}}}}};
  ASSERT_EQ(post_ingest(hub.port(), hub.device_token["w-b"], batch).status, 200u);
  const auto [b, c] = hub.pool().with([](db::pg::connection& conn) {
    return std::pair(db::pg::count_record(conn, "w-b").episodes, db::pg::count_record(conn, "w-c").episodes);
  });
  EXPECT_EQ(b, 1);
  EXPECT_EQ(c, 0);
  // A new token for w-b revokes the old one.
  const std::string old = hub.device_token["w-b"];
  hub.pool().with(
      [](db::pg::connection& conn) { return server::hub::create_device_token(conn, "w-b", server::host_now_s()); });
  EXPECT_EQ(post_ingest(hub.port(), old, batch).status, 401u);
}

// Every endpoint with a clinician (follows w-a), a clinician who follows nobody, an admin and a
// device token. Never a byte of another wearer's data: 404 for a wearer one may not see.
TEST_F(hub_api, who_sees_whom_on_every_endpoint) {
  fill();
  const std::vector<std::string> resources = {"/status",
                                              "/episodes",
                                              "/episodes?format=csv",
                                              "/gaps",
                                              "/summaries/daily",
                                              "/summaries/daily?format=csv",
                                              "/summaries/daily?format=fhir"};
  for (const auto& res : resources) {
    for (const auto* w : {"w-a", "w-b", "w-c"}) {
      const std::string target = std::string("/api/v1/wearers/") + w + res;
      const bool mine = std::string(w) == "w-a";
      const auto as_dr = get(hub.port(), target, hub.clinician_token);
      EXPECT_EQ(as_dr.status, mine ? 200u : 404u) << target << ": " << as_dr.body;
      if (!mine) {
        EXPECT_EQ(as_dr.body.find("walking_s"), std::string::npos) << target;
        EXPECT_EQ(as_dr.body.find("start_t_s"), std::string::npos) << target;
      }
      EXPECT_EQ(get(hub.port(), target, hub.stranger_token).status, 404u) << target;
      EXPECT_EQ(get(hub.port(), target, hub.admin_token).status, 200u) << target;
      EXPECT_EQ(get(hub.port(), target, hub.device_token[w]).status, 403u) << target;
    }
    // Without a token (once per resource: failed authentications are rate-limited per address).
    EXPECT_EQ(get(hub.port(), "/api/v1/wearers/w-a" + res, "").status, 401u) << res;
  }
  // The list.
  auto list = body_of(get(hub.port(), "/api/v1/wearers", hub.clinician_token));
  ASSERT_EQ(list["wearers"].size(), 1u);
  EXPECT_EQ(list["wearers"][0]["id"], "w-a");
  EXPECT_EQ(list["total"], 1);
  EXPECT_TRUE(body_of(get(hub.port(), "/api/v1/wearers", hub.stranger_token))["wearers"].empty());
  EXPECT_EQ(body_of(get(hub.port(), "/api/v1/wearers", hub.admin_token))["wearers"].size(), 3u);
  EXPECT_EQ(get(hub.port(), "/api/v1/wearers", hub.device_token["w-a"]).status, 403u);
  // The stream lives at home: none at the hub, for anyone.
  EXPECT_EQ(get(hub.port(), "/api/v1/wearers/w-a/stream", hub.clinician_token).status, 426u);
  // The admin routes: admins only, as at home.
  for (const auto* route : {"/api/v1/users", "/api/v1/tokens", "/api/v1/audit"}) {
    EXPECT_EQ(get(hub.port(), route, hub.admin_token).status, 200u) << route;
    EXPECT_EQ(get(hub.port(), route, hub.clinician_token).status, 403u) << route;
    EXPECT_EQ(get(hub.port(), route, hub.stranger_token).status, 403u) << route;
    EXPECT_EQ(get(hub.port(), route, hub.device_token["w-a"]).status, 403u) << route;
  }
  EXPECT_EQ(get(hub.port(), "/api/v1/users", "").status, 401u);
  for (const auto* token : {&hub.clinician_token, &hub.device_token["w-a"]}) {
    const auto r = fetch(hub.port(), bhttp::verb::post, "/api/v1/users",
                         {{"Authorization", "Bearer " + *token}, {"Content-Type", "application/json"}},
                         R"({"name":"eve","role":"admin","password":"eve-password"})");
    EXPECT_EQ(r.status, 403u) << r.body;
    EXPECT_EQ(
        fetch(hub.port(), bhttp::verb::delete_, "/api/v1/users/boss", {{"Authorization", "Bearer " + *token}}).status,
        403u);
  }
  EXPECT_EQ(get(hub.port(), "/api/v1/session", hub.device_token["w-a"]).status, 403u);
  EXPECT_EQ(get(hub.port(), "/api/v1/session", hub.clinician_token).status, 200u);
  // Every read is in the access log.
  hub.gate().flush();
  const auto log = hub.pool().with([](db::pg::connection& c) { return db::pg::access_log(c, 0, 1e12, 1000); });
  bool dr_read_a = false, anyone_read_c_as_dr = false;
  for (const auto& a : log) {
    if (a.user == "dr" && a.wearer_id == "w-a" && a.action == "summaries/daily") dr_read_a = true;
    if (a.user == "dr" && a.wearer_id == "w-c") anyone_read_c_as_dr = true;
  }
  EXPECT_TRUE(dr_read_a);
  EXPECT_FALSE(anyone_read_c_as_dr);
}

// The home's admin API over the hub's PostgreSQL: users, passwords, API tokens, the access log.
TEST_F(hub_api, the_admin_routes_manage_users_and_tokens_in_postgresql) {
  fill();
  const auto admin = [&](bhttp::verb v, const std::string& target, const std::string& body = {}) {
    return fetch(hub.port(), v, target,
                 {{"Authorization", "Bearer " + hub.admin_token}, {"Content-Type", "application/json"}}, body);
  };
  auto r = admin(bhttp::verb::post, "/api/v1/users", R"({"name":"dr-new","role":"clinician","password":"pw-123456"})");
  ASSERT_EQ(r.status, 201u) << r.body;
  EXPECT_EQ(body_of(r)["role"], "clinician");
  EXPECT_EQ(admin(bhttp::verb::post, "/api/v1/users", R"({"name":"dr-new","role":"clinician","password":"pw-123456"})")
                .status,
            409u);
  EXPECT_EQ(
      admin(bhttp::verb::post, "/api/v1/users", R"({"name":"Bad Name","role":"clinician","password":"pw-123456"})")
          .status,
      400u);
  EXPECT_EQ(admin(bhttp::verb::post, "/api/v1/users", R"({"name":"short","role":"clinician","password":"pw"})").status,
            400u);
  auto users = body_of(admin(bhttp::verb::get, "/api/v1/users"))["users"];
  std::vector<std::string> names;
  for (const auto& u : users) names.push_back(u["name"]);
  EXPECT_EQ(names, (std::vector<std::string>{"dr", "nobody", "boss", "dr-new"}));
  // The new user logs in; a new password ends the session.
  const std::string origin = "http://127.0.0.1:" + std::to_string(hub.port());
  const auto login = [&](const std::string& password) {
    return fetch(hub.port(), bhttp::verb::post, "/api/v1/session",
                 {{"Content-Type", "application/json"}, {"Origin", origin}},
                 R"({"user":"dr-new","password":")" + password + R"("})");
  };
  r = login("pw-123456");
  ASSERT_EQ(r.status, 200u) << r.body;
  const auto cookie = r.header("set-cookie").substr(0, r.header("set-cookie").find(';'));
  EXPECT_EQ(fetch(hub.port(), bhttp::verb::get, "/api/v1/session", {{"Cookie", cookie}}).status, 200u);
  EXPECT_EQ(admin(bhttp::verb::post, "/api/v1/users/dr-new/password", R"({"password":"pw-654321"})").status, 200u);
  EXPECT_EQ(fetch(hub.port(), bhttp::verb::get, "/api/v1/session", {{"Cookie", cookie}}).status, 401u);
  EXPECT_EQ(admin(bhttp::verb::post, "/api/v1/users/ghost/password", R"({"password":"pw-654321"})").status, 404u);
  // A token for the new user, listed, working, revoked.
  r = admin(bhttp::verb::post, "/api/v1/tokens", R"({"user":"dr-new","expires_days":30})");
  ASSERT_EQ(r.status, 201u) << r.body;
  const auto token = body_of(r)["token"].get<std::string>();
  const auto id = body_of(r)["id"].get<std::int64_t>();
  EXPECT_GT(body_of(r)["expires_t_s"].get<double>(), now + 29 * 86400);
  EXPECT_EQ(get(hub.port(), "/api/v1/wearers", token).status, 200u);
  const auto tokens = body_of(admin(bhttp::verb::get, "/api/v1/tokens"))["tokens"];
  ASSERT_EQ(tokens.size(), 4u);
  EXPECT_EQ(tokens[3]["user"], "dr-new");
  EXPECT_TRUE(tokens[3]["revoked_t_s"].is_null());
  EXPECT_EQ(admin(bhttp::verb::post, "/api/v1/tokens", R"({"user":"dr-new","expires_days":0})").status, 400u);
  EXPECT_EQ(admin(bhttp::verb::post, "/api/v1/tokens", R"({"user":"ghost"})").status, 404u);
  EXPECT_EQ(admin(bhttp::verb::delete_, "/api/v1/tokens/" + std::to_string(id)).status, 200u);
  EXPECT_EQ(get(hub.port(), "/api/v1/wearers", token).status, 401u);
  EXPECT_EQ(admin(bhttp::verb::delete_, "/api/v1/tokens/" + std::to_string(id)).status, 404u);
  // Users go, but never the last admin.
  EXPECT_EQ(admin(bhttp::verb::delete_, "/api/v1/users/dr-new").status, 200u);
  EXPECT_EQ(admin(bhttp::verb::delete_, "/api/v1/users/dr-new").status, 404u);
  EXPECT_EQ(admin(bhttp::verb::delete_, "/api/v1/users/boss").status, 409u);
  EXPECT_EQ(body_of(admin(bhttp::verb::get, "/api/v1/users"))["users"].size(), 3u);
  // The access log: the admin's operations and the clinician's reads, newest first.
  EXPECT_EQ(get(hub.port(), "/api/v1/wearers/w-a/summaries/daily", hub.clinician_token).status, 200u);
  const auto entries = body_of(admin(bhttp::verb::get, "/api/v1/audit?limit=500"))["entries"];
  bool removed = false, read = false;
  for (const auto& e : entries) {
    if (e["user"] == "boss" && e["action"] == "admin DELETE users") removed = true;
    if (e["user"] == "dr" && e["action"] == "summaries/daily" && e["wearer_id"] == "w-a") read = true;
  }
  EXPECT_TRUE(removed) << entries.dump();
  EXPECT_TRUE(read) << entries.dump();
  EXPECT_EQ(admin(bhttp::verb::get, "/api/v1/audit?limit=0").status, 400u);
}

TEST_F(hub_api, a_session_login_at_the_hub_sees_what_its_user_may) {
  fill();
  const std::string origin = "http://127.0.0.1:" + std::to_string(hub.port());
  auto r = fetch(
      hub.port(), bhttp::verb::post, "/api/v1/session",
      {{"Content-Type", "application/json"}, {"Origin", origin}, {"Host", "127.0.0.1:" + std::to_string(hub.port())}},
      R"({"user":"dr","password":"dr-password"})");
  ASSERT_EQ(r.status, 200u) << r.body;
  const auto cookie = r.header("set-cookie").substr(0, r.header("set-cookie").find(';'));
  r = fetch(hub.port(), bhttp::verb::get, "/api/v1/wearers", {{"Cookie", cookie}});
  ASSERT_EQ(r.status, 200u);
  EXPECT_EQ(body_of(r)["wearers"].size(), 1u);
  EXPECT_EQ(fetch(hub.port(), bhttp::verb::get, "/api/v1/wearers/w-b/summaries/daily", {{"Cookie", cookie}}).status,
            404u);
  r = fetch(
      hub.port(), bhttp::verb::post, "/api/v1/session",
      {{"Content-Type", "application/json"}, {"Origin", origin}, {"Host", "127.0.0.1:" + std::to_string(hub.port())}},
      R"({"user":"dr","password":"wrong-password"})");
  EXPECT_EQ(r.status, 401u);
}

TEST_F(hub_api, the_wearers_list_pages_and_sorts_by_walking_against_the_baseline) {
  fill();
  auto j = body_of(get(hub.port(), "/api/v1/wearers?sort=-week_vs_baseline", hub.admin_token));
  ASSERT_EQ(j["wearers"].size(), 3u);
  // w-a: baseline mean of 1700..2300 = 2000, week mean 1300 (1000..1600): 0.65; w-b: 5000 vs 3300: 0.66;
  // w-c has no summaries: last either way.
  EXPECT_EQ(j["wearers"][0]["id"], "w-b");
  EXPECT_EQ(j["wearers"][1]["id"], "w-a");
  EXPECT_EQ(j["wearers"][2]["id"], "w-c");
  const auto& a = j["wearers"][1];
  EXPECT_DOUBLE_EQ(a["baseline_walking_s"].get<double>(), 2000);
  EXPECT_DOUBLE_EQ(a["week_walking_s"].get<double>(), 1300);
  EXPECT_DOUBLE_EQ(a["week_vs_baseline"].get<double>(), 0.65);
  EXPECT_EQ(a["height_m"], 1.64);
  EXPECT_EQ(a["link"], "up");
  EXPECT_EQ(a["state"], "walking");
  ASSERT_EQ(a["last_7d"].size(), 7u);
  EXPECT_EQ(a["invalid_days_7d"], 0);
  EXPECT_EQ(j["wearers"][2]["link"], "unknown");
  EXPECT_EQ(j["wearers"][2]["invalid_days_7d"], 7);
  EXPECT_TRUE(j["wearers"][2]["week_vs_baseline"].is_null());

  j = body_of(get(hub.port(), "/api/v1/wearers?sort=name&limit=2", hub.admin_token));
  ASSERT_EQ(j["wearers"].size(), 2u);
  EXPECT_EQ(j["wearers"][0]["name"], "Anna");
  EXPECT_EQ(j["total"], 3);
  ASSERT_TRUE(j["next_cursor"].is_string());
  j = body_of(get(hub.port(), "/api/v1/wearers?sort=name&limit=2&cursor=" + j["next_cursor"].get<std::string>(),
                  hub.admin_token));
  ASSERT_EQ(j["wearers"].size(), 1u);
  EXPECT_EQ(j["wearers"][0]["name"], "Carla");
  EXPECT_TRUE(j["next_cursor"].is_null());
  EXPECT_EQ(get(hub.port(), "/api/v1/wearers?sort=shoe_size", hub.admin_token).status, 400u);
  EXPECT_EQ(get(hub.port(), "/api/v1/wearers?cursor=zz", hub.admin_token).status, 400u);
  EXPECT_EQ(get(hub.port(), "/api/v1/wearers?limit=0", hub.admin_token).status, 400u);
}

// Keyset paging: for every sort, both ways, the pages followed by their cursors (one and two rows
// each) list exactly the one-page order; a wearer whose newest summary is yesterday's (the
// overview's shifted path) gets the figures overview_of computes at home from the same days.
TEST_F(hub_api, every_sort_pages_by_key_exactly_as_one_page) {
  fill();
  // w-c (New York): its local days 1..14 ago only, two of them not valid.
  const auto ny = db::load_time_zone("America/New_York");
  const auto ny_today = ny.local_date(server::host_now_s());
  const auto ny_ago = [&](int d) {
    return core::to_string(core::civil_from_days(core::days_from_civil(ny_today) - d));
  };
  std::vector<core::daily_summary> days;
  json items = json::array();
  for (int d = 1; d <= 14; ++d) {
    days.push_back(day_of(ny_ago(d), "America/New_York", 500.0 + 50 * d, d != 3 && d != 9));
    items.push_back({{"id", d}, {"summary", server::records::day_json(days.back())}});
  }
  ASSERT_EQ(post_ingest(hub.port(), hub.device_token["w-c"], {{"sent_t_s", now}, {"items", items}}).status, 200u);
  const auto all = body_of(get(hub.port(), "/api/v1/wearers?sort=id", hub.admin_token))["wearers"];
  ASSERT_EQ(all.size(), 3u);
  const auto& c = all[2];
  ASSERT_EQ(c["id"], "w-c");
  const auto o = server::http::overview_of(days, ny_today);
  EXPECT_EQ(c["walking_today_s"], 0);  // no summary today: 0, as at home
  EXPECT_EQ(c["week_walking_s"], *o.week_walking_s);
  EXPECT_EQ(c["baseline_walking_s"], *o.baseline_walking_s);
  EXPECT_EQ(c["invalid_days_7d"], o.invalid_days_7d);
  EXPECT_EQ(c["invalid_days_7d"], 1);
  ASSERT_EQ(c["last_7d"].size(), 7u);
  EXPECT_TRUE(c["last_7d"][6]["walking_s"].is_null());
  EXPECT_EQ(c["last_7d"][5]["walking_s"], 550.0);
  EXPECT_EQ(c["last_7d"][5]["date"], ny_ago(1));

  for (const char* sort :
       {"name", "id", "walking_today", "today_vs_baseline", "week_vs_baseline", "invalid_days", "last_sample"})
    for (const char* dir : {"", "-"}) {
      const std::string base = std::string("/api/v1/wearers?sort=") + dir + sort;
      std::vector<std::string> whole;
      const auto one_page = get(hub.port(), base, hub.admin_token);
      const auto listed = body_of(one_page);
      for (const auto& r : listed["wearers"]) whole.push_back(r["id"]);
      ASSERT_EQ(whole.size(), 3u) << base << ": " << one_page.status << " " << one_page.body;
      for (const int limit : {1, 2}) {
        std::vector<std::string> paged;
        std::string cursor;
        for (int page = 0; page < 5; ++page) {
          const auto j = body_of(get(hub.port(), base + "&limit=" + std::to_string(limit) + cursor, hub.admin_token));
          ASSERT_TRUE(j.is_object()) << base << cursor;
          EXPECT_EQ(j["total"], 3);
          for (const auto& r : j["wearers"]) paged.push_back(r["id"]);
          if (j["next_cursor"].is_null()) break;
          cursor = "&cursor=" + j["next_cursor"].get<std::string>();
        }
        EXPECT_EQ(paged, whole) << base << " limit " << limit;
      }
    }
  // A cursor is bound to its sort.
  const auto j = body_of(get(hub.port(), "/api/v1/wearers?sort=name&limit=1", hub.admin_token));
  const auto cursor = j["next_cursor"].get<std::string>();
  EXPECT_EQ(get(hub.port(), "/api/v1/wearers?sort=name&limit=1&cursor=" + cursor, hub.admin_token).status, 200u);
  EXPECT_EQ(get(hub.port(), "/api/v1/wearers?sort=-name&limit=1&cursor=" + cursor, hub.admin_token).status, 400u);
  EXPECT_EQ(get(hub.port(), "/api/v1/wearers?sort=id&limit=1&cursor=" + cursor, hub.admin_token).status, 400u);
  EXPECT_EQ(get(hub.port(), "/api/v1/wearers?sort=name&cursor=" + cursor.substr(0, cursor.size() - 1), hub.admin_token)
                .status,
            400u);
}

TEST_F(hub_api, status_is_the_homes_last_with_its_age) {
  fill();
  const auto j = body_of(get(hub.port(), "/api/v1/wearers/w-a/status", hub.clinician_token));
  EXPECT_EQ(j["wearer_id"], "w-a");
  EXPECT_EQ(j["link"]["state"], "up");
  EXPECT_TRUE(j["uplink"]["age_s"].is_number());
  const auto c = body_of(get(hub.port(), "/api/v1/wearers/w-c/status", hub.admin_token));
  EXPECT_EQ(c["link"]["state"], "unknown");
  EXPECT_TRUE(c["uplink"]["age_s"].is_null());
  // The episode in progress is listed first, and goes once it arrives closed.
  auto e = body_of(get(hub.port(), "/api/v1/wearers/w-a/episodes?limit=3", hub.clinician_token));
  ASSERT_GE(e["episodes"].size(), 1u);
  EXPECT_EQ(e["episodes"][0]["in_progress"], true);
  const auto open_start = e["episodes"][0]["start_t_s"].get<double>();
  ASSERT_EQ(
      post_ingest(
          hub.port(), hub.device_token["w-a"],
          {{"items",
            {{{"id", 99},
              {"episode", server::records::episode_json(ep(core::state::walking, open_start, open_start + 40, 50))}}}}})
          .status,
      200u);
  e = body_of(get(hub.port(), "/api/v1/wearers/w-a/episodes?limit=3", hub.clinician_token));
  EXPECT_EQ(e["episodes"][0]["in_progress"], false);
  EXPECT_EQ(e["episodes"][0]["start_t_s"].get<double>(), open_start);
}

}  // namespace
}  // namespace insoled::test
