// `insoled import`: a recording through the daemon's pipeline into the database, equal
// to what `insoled summarize` prints of it, and never stored twice.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "db/episode_store.hpp"
#include "tests/support/process.hpp"
#include "tests/support/temp_dir.hpp"

using namespace insoled;

namespace {

constexpr const char* start = "2026-06-01T06:00:00Z";
constexpr double start_t_s = 1780293600;

// A simulated hour of a day at home.
std::string simulated_hour(const test::temp_dir& dir) {
  const auto rec = dir.file("day.csv");
  EXPECT_EQ(test::run_insoled({"simulate", "day", "--hours", "1", "--group", "healthy", "--seed", "5", "--out", rec})
                .exit_code,
            0);
  return rec;
}

}  // namespace

TEST(import_command, an_import_stores_what_summarize_prints_of_the_same_file) {
  test::temp_dir dir;
  const auto rec = simulated_hour(dir);
  const auto db_path = dir.file("insoled.db");
  const auto summary = test::run_insoled({"summarize", rec, "--tz", "UTC", "--start", start, "--json"});
  ASSERT_EQ(summary.exit_code, 0) << summary.err;
  const auto imported = test::run_insoled({"import", rec, "--start", start, "--set", "storage.database=" + db_path});
  ASSERT_EQ(imported.exit_code, 0) << imported.err;
  EXPECT_NE(imported.out.find("imported " + rec + " into " + db_path + ": "), std::string::npos) << imported.out;

  const auto want = nlohmann::json::parse(summary.out);
  db::episode_store store(db_path);
  const auto eps = store.episodes_between(0, 1e12);
  ASSERT_EQ(eps.size(), want["episodes"].size());
  ASSERT_FALSE(eps.empty());
  EXPECT_DOUBLE_EQ(eps.front().start_t_s, start_t_s);
  for (std::size_t i = 0; i < eps.size(); ++i) {
    const auto& w = want["episodes"][i];
    EXPECT_EQ(w["state"], eps[i].st == core::state::walking    ? "walking"
                          : eps[i].st == core::state::standing ? "standing"
                                                               : "off_feet");
    EXPECT_DOUBLE_EQ(w["start_t_s"].get<double>(), eps[i].start_t_s) << i;
    EXPECT_DOUBLE_EQ(w["end_t_s"].get<double>(), eps[i].end_t_s) << i;
    EXPECT_EQ(w["steps"].get<long>(), eps[i].steps) << i;
    EXPECT_EQ(w["cut_short"].get<bool>(), eps[i].cut_short) << i;
  }
  const auto day = core::time_zone::utc().local_date(start_t_s);
  const auto days = store.summaries_between(day, day);
  ASSERT_EQ(days.size(), 1u);
  ASSERT_EQ(want["days"].size(), 1u);
  const auto& d = want["days"][0];
  EXPECT_DOUBLE_EQ(d["coverage_s"].get<double>(), days[0].coverage_s);
  EXPECT_DOUBLE_EQ(d["walking_s"].get<double>(), days[0].walking_s);
  EXPECT_DOUBLE_EQ(d["standing_s"].get<double>(), days[0].standing_s);
  EXPECT_DOUBLE_EQ(d["off_feet_s"].get<double>(), days[0].off_feet_s);
  EXPECT_EQ(d["steps"].get<long>(), days[0].steps);
  EXPECT_EQ(d["walking_bouts"].get<long>(), days[0].walking_bouts);
  EXPECT_EQ(d["sit_to_stand"].get<long>(), days[0].sit_to_stand);
}

TEST(import_command, a_second_import_of_the_same_day_is_refused_and_stores_nothing) {
  test::temp_dir dir;
  const auto rec = simulated_hour(dir);
  const auto db_path = dir.file("insoled.db");
  const std::vector<std::string> args = {"import", rec, "--start", start, "--set", "storage.database=" + db_path};
  ASSERT_EQ(test::run_insoled(args).exit_code, 0);
  const auto before = db::episode_store(db_path).episodes_between(0, 1e12).size();
  const auto again = test::run_insoled(args);
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_EQ(again.err, "insoled import: " + db_path +
                           " already holds episodes between 2026-06-01T06:00:00.00+00:00 and "
                           "2026-06-01T07:00:00.00+00:00 (imported before?): nothing imported\n");
  // Half an hour later overlaps too; the day after does not.
  EXPECT_EQ(
      test::run_insoled({"import", rec, "--start", "2026-06-01T06:30:00Z", "--set", "storage.database=" + db_path})
          .exit_code,
      1);
  EXPECT_EQ(db::episode_store(db_path).episodes_between(0, 1e12).size(), before);
  EXPECT_EQ(
      test::run_insoled({"import", rec, "--start", "2026-06-02T06:00:00Z", "--set", "storage.database=" + db_path})
          .exit_code,
      0);
  EXPECT_EQ(db::episode_store(db_path).episodes_between(0, 1e12).size(), 2 * before);
}

TEST(import_command, a_recording_without_a_start_needs_one_and_one_with_a_start_header_uses_it) {
  test::temp_dir dir;
  const auto rec = simulated_hour(dir);
  const auto db_path = dir.file("insoled.db");
  const auto r = test::run_insoled({"import", rec, "--set", "storage.database=" + db_path});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "insoled import: " + rec +
                       " has no '# start:' line saying when it was recorded: give --start, e.g. --start "
                       "2026-12-16T08:00:00+01:00\n");
  // The same file with the header line.
  std::ifstream in(rec);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  const auto with_start = dir.write("with_start.csv", "# start: 2026-06-01T08:00:00+02:00\n" + text);
  ASSERT_EQ(test::run_insoled({"import", with_start, "--set", "storage.database=" + db_path}).exit_code, 0);
  const auto eps = db::episode_store(db_path).episodes_between(0, 1e12);
  ASSERT_FALSE(eps.empty());
  EXPECT_DOUBLE_EQ(eps.front().start_t_s, start_t_s);
}

TEST(import_command, an_import_beside_a_running_daemon_leaves_its_episode_in_progress_alone) {
  test::temp_dir dir;
  const auto rec = simulated_hour(dir);
  const auto db_path = dir.file("insoled.db");
  // What a running daemon keeps in the file: the checkpoint of the episode it is in (a day later).
  core::episode open{.st = core::state::walking,
                     .start_t_s = start_t_s + 86400,
                     .end_t_s = start_t_s + 86430,
                     .steps = 30,
                     .classifier = "ann",
                     .mean_confidence = 0.9};
  {
    db::episode_store daemon_store(db_path);
    const db::store_item item{db::checkpoint{open}};
    daemon_store.write(std::span(&item, 1));
  }
  ASSERT_EQ(test::run_insoled({"import", rec, "--start", start, "--set", "storage.database=" + db_path}).exit_code, 0);
  db::store_options look;
  look.recover_in_progress = false;  // read it as the daemon would find it, without recovering it here
  db::episode_store after(db_path, look);
  const auto still = after.in_progress();
  ASSERT_TRUE(still) << "the import recovered the daemon's open episode as if it had crashed";
  EXPECT_EQ(still->start_t_s, open.start_t_s);
  for (const auto& e : after.episodes_between(start_t_s + 86400, start_t_s + 86500))
    EXPECT_LT(e.end_t_s, open.start_t_s) << "stored as a closed episode: " << e.start_t_s;
}
