#include "db/postgres/hub_records.hpp"

#include <gtest/gtest.h>

#include "db/postgres/hub_accounts.hpp"
#include "db/postgres/hub_schema.hpp"
#include "db/postgres/pg_error.hpp"
#include "tests/support/shared_postgres.hpp"
#include "tests/support/test_episode.hpp"

namespace insoled::db::pg {
namespace {

core::episode ep(core::state s, double start, double end, long steps = 0, bool cut = false) {
  return ::insoled::test::test_episode(s, start, end, steps, 0.8125, 0.25, cut);
}

core::daily_summary day(const std::string& date, double walking_s) {
  core::daily_summary d;
  d.date = date;
  d.tz = "Europe/Berlin";
  d.coverage_s = 40000.5;
  d.valid = true;
  d.walking_s = walking_s;
  d.standing_s = 1000;
  d.off_feet_s = 38000.5 - walking_s;
  d.walking_bouts = 12;
  d.bouts_lt10s = 3;
  d.bouts_10_30s = 4;
  d.bouts_30_60s = 2;
  d.bouts_ge60s = 3;
  d.bout_median_s = 21.5;
  d.bout_p90_s = 88.25;
  d.bout_longest_s = 301.125;
  d.steps = 4321;
  d.cadence_spm = 101.3;
  d.sit_to_stand = 9;
  for (std::size_t h = 0; h < 24; ++h) d.walking_min_by_hour[h] = 0.1 * static_cast<double>(h) + 1.0 / 3;
  return d;
}

class HubRecords : public ::testing::Test {
 protected:
  void SetUp() override {
    migrate_hub(c);
    put_wearer(c, {"w1", "Ann", "patient", "Europe/Berlin", 1.68, "insole 7", 100});
  }
  connection c{test::fresh_database()};
};

TEST_F(HubRecords, WearersAreCheckedAndUpdated) {
  auto w = get_wearer(c, "w1");
  ASSERT_TRUE(w);
  EXPECT_EQ(w->name, "Ann");
  EXPECT_EQ(w->height_m, 1.68);
  put_wearer(c, {"w1", "Ann B.", "patient", "Europe/Berlin", 1.69, "insole 7", 999});
  w = get_wearer(c, "w1");
  EXPECT_EQ(w->name, "Ann B.");
  EXPECT_EQ(w->created_t_s, 100);  // kept
  try {
    put_wearer(c, {"bad id!", "x", "patient", "UTC", 1.7, "", 0});
    FAIL();
  } catch (const pg_error& e) {
    EXPECT_EQ(e.sqlstate(), "23514");
  }
  EXPECT_THROW(put_wearer(c, {"w2", "x", "elderly", "UTC", 1.7, "", 0}), pg_error);
}

TEST_F(HubRecords, EpisodeUpsertsNeverDuplicateAndCorrectionsOverwrite) {
  const std::vector<core::episode> batch = {ep(core::state::walking, 1000.125, 1030.5, 40),
                                            ep(core::state::standing, 1030.5, 1100, 0),
                                            ep(core::state::off_feet, 1100, 5000.75, 0, true)};
  upsert_episodes(c, "w1", batch);
  upsert_episodes(c, "w1", batch);  // a retry
  EXPECT_EQ(count_record(c, "w1").episodes, 3);
  auto corrected = batch[1];
  corrected.end_t_s = 1101;
  corrected.steps = 2;
  corrected.faulty_sensors = 0b1000010000;           // l_heel and r_heel had a fault declared
  upsert_episodes(c, "w1", {corrected, corrected});  // twice in one batch: the last wins
  episode_range q;
  q.from_t_s = 0;
  q.to_t_s = 1e10;
  const auto got = get_episodes(c, "w1", q);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0].start_t_s, 1100);  // newest first
  EXPECT_TRUE(got[0].cut_short);
  EXPECT_EQ(got[1].end_t_s, 1101);
  EXPECT_EQ(got[1].steps, 2);
  EXPECT_EQ(got[1].faulty_sensors, 0b1000010000);
  EXPECT_EQ(got[0].faulty_sensors, 0);
  EXPECT_EQ(got[2].start_t_s, 1000.125);
  EXPECT_EQ(got[2].classifier, "ann");
  EXPECT_EQ(got[2].mean_confidence, 0.8125);
  q.state = core::state::walking;
  EXPECT_EQ(get_episodes(c, "w1", q).size(), 1u);
  q.state.reset();
  q.before_start_t_s = 1100;
  q.limit = 1;
  const auto page = get_episodes(c, "w1", q);
  ASSERT_EQ(page.size(), 1u);
  EXPECT_EQ(page[0].start_t_s, 1030.5);
  q = {};
  q.from_t_s = 1031;
  q.to_t_s = 1099;  // overlap only
  EXPECT_EQ(get_episodes(c, "w1", q).size(), 1u);
}

TEST_F(HubRecords, AnUnknownWearerIsAForeignKeyViolation) {
  try {
    upsert_episodes(c, "nobody", {ep(core::state::walking, 1, 2)});
    FAIL();
  } catch (const pg_error& e) {
    EXPECT_EQ(e.sqlstate(), "23503") << e.what();
  }
}

TEST_F(HubRecords, SummariesRoundTripEveryField) {
  const auto d1 = day("2026-12-14", 3600.5), d2 = day("2026-12-15", 1800.25);
  upsert_summaries(c, "w1", {d1, d2});
  upsert_summaries(c, "w1", {d2});
  auto d2b = d2;
  d2b.walking_s = 1900;
  d2b.valid = false;
  upsert_summaries(c, "w1", {d2b});
  const auto got = get_summaries(c, "w1", {2026, 12, 1}, {2026, 12, 31});
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].date, "2026-12-14");
  EXPECT_EQ(got[0].tz, d1.tz);
  EXPECT_EQ(got[0].coverage_s, d1.coverage_s);
  EXPECT_EQ(got[0].bout_p90_s, d1.bout_p90_s);
  EXPECT_EQ(got[0].cadence_spm, d1.cadence_spm);
  EXPECT_EQ(got[0].sit_to_stand, d1.sit_to_stand);
  EXPECT_EQ(got[0].walking_min_by_hour, d1.walking_min_by_hour);
  EXPECT_EQ(got[1].walking_s, 1900);
  EXPECT_FALSE(got[1].valid);
  EXPECT_EQ(count_record(c, "w1").summaries, 2);
}

TEST_F(HubRecords, GapsInProgressAndStatus) {
  upsert_gaps(c, "w1", {{10, 20}, {30, 31.5}});
  upsert_gaps(c, "w1", {{30, 32}});
  const auto g = get_gaps(c, "w1", 0, 100);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[1].end_t_s, 32);
  EXPECT_FALSE(get_in_progress(c, "w1"));
  put_in_progress(c, "w1", ep(core::state::walking, 50, 60, 7));
  auto open = ep(core::state::walking, 50, 65, 9);
  open.faulty_sensors = 1 << 6;
  put_in_progress(c, "w1", open);
  ASSERT_TRUE(get_in_progress(c, "w1"));
  EXPECT_EQ(get_in_progress(c, "w1")->end_t_s, 65);
  EXPECT_EQ(get_in_progress(c, "w1")->faulty_sensors, 1 << 6);
  put_in_progress(c, "w1", std::nullopt);
  EXPECT_FALSE(get_in_progress(c, "w1"));
  put_status(c, {"w1", 1000, 999, "up", "walking", 998.5, R"({"link":{"state":"up"}})"});
  put_status(c, {"w1", 1001, 990, "down", std::nullopt, std::nullopt, "{}"});  // older: ignored
  const auto s = get_status(c, "w1");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->link, "up");
  EXPECT_EQ(s->state, "walking");
  EXPECT_EQ(s->last_sample_t_s, 998.5);
}

TEST_F(HubRecords, AccountsDeviceTokensAndAssignments) {
  const auto id = add_user(c, "dr", "clinician", "$argon2id$x", 5);
  EXPECT_EQ(find_user(c, "dr")->id, id);
  EXPECT_THROW(add_user(c, "dr", "admin", "h", 5), pg_error);
  hash32 h1{}, h2{};
  h1[0] = std::byte{1};
  h2[0] = std::byte{2};
  const auto t1 = replace_device_token(c, "w1", h1, 10);
  const auto t2 = replace_device_token(c, "w1", h2, 11);  // the old one is revoked
  EXPECT_NE(t1, t2);
  EXPECT_TRUE(find_device_token(c, h1)->revoked_t_s);
  EXPECT_FALSE(find_device_token(c, h2)->revoked_t_s);
  EXPECT_EQ(find_device_token(c, h2)->wearer_id, "w1");
  EXPECT_FALSE(is_assigned(c, id, "w1"));
  assign(c, id, "w1");
  assign(c, id, "w1");
  EXPECT_TRUE(is_assigned(c, id, "w1"));
  EXPECT_EQ(assigned_wearers(c, id), std::vector<std::string>{"w1"});
  add_session(c, id, h1, "csrf", 20);
  ASSERT_TRUE(find_session(c, h1));
  EXPECT_EQ(find_session(c, h1)->user.name, "dr");
  EXPECT_TRUE(delete_session(c, h1));
  append_access(c, {{30, 1, id, "dr", std::nullopt, "summaries", "w1", "127.0.0.1"},
                    {31, 2, id, "dr", 7, "episodes", "w1", "127.0.0.1"}});
  const auto log = access_log(c, 0, 100, 10);
  ASSERT_EQ(log.size(), 2u);
  EXPECT_EQ(log[0].action, "episodes");
  EXPECT_EQ(log[0].token_id, 7);
  EXPECT_EQ(log[0].count, 2);
  EXPECT_FALSE(log[1].token_id);
  EXPECT_TRUE(remove_user(c, "dr"));
  EXPECT_FALSE(is_assigned(c, id, "w1"));  // cascade
}

}  // namespace
}  // namespace insoled::db::pg
