// One set of routes over two stores: the home's record, sent to the hub, reads back through the
// hub's API exactly as through the home's (the same episodes, gaps, summaries, CSV and FHIR).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "db/episode_store.hpp"
#include "server/base/host_clock.hpp"
#include "server/hub/hub_admin.hpp"
#include "server/records/activity_json.hpp"
#include "tests/server/http/http_test_support.hpp"
#include "tests/server/hub/hub_fixture.hpp"

namespace insoled::test {
namespace {

using nlohmann::json;
namespace bhttp = boost::beast::http;

TEST(same_api, the_hubs_copy_reads_back_as_the_home_serves_it) {
  http_fixture home;  // 250 episodes, gaps, 30 days of summaries, an episode in progress
  hub_fixture hub;
  const double now = server::host_now_s();
  const std::string device = hub.pool().with([&](db::pg::connection& c) {
    server::hub::put_wearer_checked(c, {wearer_id, "Test Wearer", "patient", "UTC", 1.70, "", now});
    server::hub::assign_checked(c, "dr", wearer_id);
    return server::hub::create_device_token(c, wearer_id, now);
  });
  // The home's record as its uplink sends it.
  db::store_options read_only;
  read_only.read_only = true;  // no crash recovery: the home's checkpoint stays the episode in progress
  db::episode_store store(home.db_path(), read_only);
  json items = json::array();
  std::int64_t id = 0;
  for (const auto& e : store.episodes_between(0, now + 86400))
    items.push_back({{"id", ++id}, {"episode", server::records::episode_json(e)}});
  for (const auto& g : store.gaps_between(0, now + 86400))
    items.push_back({{"id", ++id}, {"gap", server::records::gap_json(g)}});
  for (const auto& d : store.summaries_between({2000, 1, 1}, {2100, 1, 1}))
    items.push_back({{"id", ++id}, {"summary", server::records::day_json(d)}});
  const auto open = store.in_progress();
  ASSERT_TRUE(open);
  const auto r = fetch(hub.port(), bhttp::verb::post, "/api/v1/ingest",
                       {{"Authorization", "Bearer " + device}, {"Content-Type", "application/json"}},
                       json{{"items", items}, {"in_progress", server::records::episode_json(*open)}}.dump());
  ASSERT_EQ(r.status, 200u) << r.body;
  ASSERT_EQ(json::parse(r.body)["stored"].size(), items.size());

  const std::string base = "/api/v1/wearers/" + wearer_id;
  for (const std::string res : {"/episodes?limit=1000", "/episodes?limit=7", "/episodes?state=walking&limit=50",
                                "/episodes?format=csv&limit=1000", "/gaps?from=2000-01-01", "/summaries/daily",
                                "/summaries/daily?format=csv"}) {
    const auto at_home = get(home.port(), base + res, clinician_token);
    const auto at_hub = get(hub.port(), base + res, hub.clinician_token);
    ASSERT_EQ(at_home.status, 200u) << res;
    ASSERT_EQ(at_hub.status, 200u) << res << ": " << at_hub.body;
    EXPECT_EQ(at_hub.body, at_home.body) << res;
  }
  // Page by page with the cursors: the same pages.
  std::string cursor;
  for (int page = 0; page < 4; ++page) {
    const std::string res = "/episodes?limit=40" + (cursor.empty() ? "" : "&cursor=" + cursor);
    const auto a = json::parse(get(home.port(), base + res, clinician_token).body);
    const auto b = json::parse(get(hub.port(), base + res, hub.clinician_token).body);
    EXPECT_EQ(a, b) << res;
    if (a["next_cursor"].is_null()) break;
    cursor = a["next_cursor"].get<std::string>();
  }
  // FHIR: the same Bundle but for its own time of issue.
  auto fa = json::parse(get(home.port(), base + "/summaries/daily?format=fhir", clinician_token).body);
  auto fb = json::parse(get(hub.port(), base + "/summaries/daily?format=fhir", hub.clinician_token).body);
  fa.erase("timestamp");
  fb.erase("timestamp");
  EXPECT_EQ(fa, fb);
  // The wearers row: the same walking figures.
  const auto la = json::parse(get(home.port(), "/api/v1/wearers", clinician_token).body)["wearers"][0];
  json lb;  // dr follows w-a too
  const auto hub_list = json::parse(get(hub.port(), "/api/v1/wearers", hub.clinician_token).body);
  for (const auto& row : hub_list["wearers"])
    if (row["id"] == wearer_id) lb = row;
  ASSERT_TRUE(lb.is_object()) << hub_list.dump();
  for (const char* k :
       {"walking_today_s", "week_walking_s", "baseline_walking_s", "invalid_days_7d", "last_7d", "today"})
    EXPECT_EQ(la[k], lb[k]) << k;
  EXPECT_NEAR(la["week_vs_baseline"].get<double>(), lb["week_vs_baseline"].get<double>(), 1e-12);
}

}  // namespace
}  // namespace insoled::test
