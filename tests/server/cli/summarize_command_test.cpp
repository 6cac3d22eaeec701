// `insoled summarize` end to end: a simulated day with its ground truth, through the binary.
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/process.hpp"
#include "tests/support/temp_dir.hpp"

using insoled::test::run_insoled;

namespace {

struct truth_episode {
  double start_s, end_s;
  int state;
  long steps;
};

std::vector<truth_episode> read_truth(const std::string& path) {
  std::ifstream in(path);
  std::vector<truth_episode> out;
  std::string line;
  bool header_seen = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header_seen) {
      header_seen = true;  // start_s,end_s,state,activity,steps
      continue;
    }
    std::istringstream row(line);
    std::string f[5];
    for (auto& x : f) std::getline(row, x, ',');
    out.push_back({std::stod(f[0]), std::stod(f[1]), std::stoi(f[2]), std::stol(f[4])});
  }
  return out;
}

// The truth's walking bouts cleaned by the daemon's default rules (docs/episodes.md: a walk of at
// least 3 s; standing breaks of at most 3 s inside one bout), so that bouts compare like for like.
long cleaned_walking_bouts(const std::vector<truth_episode>& t) {
  long bouts = 0;
  double last_end = -1e9;
  for (const auto& e : t) {
    if (e.state != 1 || e.end_s - e.start_s < 3.0) continue;
    if (e.start_s - last_end > 3.0) ++bouts;
    last_end = e.end_s;
  }
  return bouts;
}

}  // namespace

TEST(summarize_command, a_simulated_day_matches_its_ground_truth) {
  insoled::test::temp_dir dir;
  const auto rec = dir.file("day.csv"), eps = dir.file("episodes.csv");
  ASSERT_EQ(run_insoled({"simulate", "day", "--hours", "6", "--group", "healthy", "--seed", "11", "--out", rec,
                         "--episodes", eps})
                .exit_code,
            0);
  const auto r = run_insoled({"summarize", rec, "--tz", "UTC", "--start", "2026-06-01T06:00:00Z", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["days"].size(), 1u);
  const auto& d = j["days"][0];
  const std::vector<std::string> fields = {"date",          "tz",           "coverage_s",         "valid",
                                           "walking_s",     "standing_s",   "off_feet_s",         "walking_bouts",
                                           "bouts_lt10s",   "bouts_10_30s", "bouts_30_60s",       "bouts_ge60s",
                                           "bout_median_s", "bout_p90_s",   "bout_longest_s",     "steps",
                                           "cadence_spm",   "sit_to_stand", "walking_min_by_hour"};
  for (const auto& f : fields) EXPECT_TRUE(d.contains(f)) << f;
  EXPECT_EQ(d.size(), fields.size());
  EXPECT_EQ(d["date"], "2026-06-01");
  EXPECT_EQ(d["walking_min_by_hour"].size(), 24u);
  EXPECT_NEAR(d["coverage_s"].get<double>(), 6 * 3600, 1.0);

  const auto truth = read_truth(eps);
  double walking_s = 0, standing_s = 0, off_feet_s = 0;
  long steps = 0;
  for (const auto& e : truth) {
    if (e.state == 1) walking_s += e.end_s - e.start_s, steps += e.steps;
    if (e.state == 0) standing_s += e.end_s - e.start_s;
    if (e.state == 2) off_feet_s += e.end_s - e.start_s;
  }
  EXPECT_NEAR(d["walking_s"].get<double>(), walking_s, 0.05 * walking_s);
  EXPECT_NEAR(d["standing_s"].get<double>(), standing_s, 0.05 * standing_s);
  EXPECT_NEAR(d["off_feet_s"].get<double>(), off_feet_s, 0.05 * off_feet_s);
  EXPECT_NEAR(d["steps"].get<double>(), static_cast<double>(steps), 0.05 * static_cast<double>(steps));
  const double bouts = static_cast<double>(cleaned_walking_bouts(truth));
  EXPECT_NEAR(d["walking_bouts"].get<double>(), bouts, 0.10 * bouts);
  for (const auto& e : j["episodes"]) EXPECT_EQ(e["classifier"], "ann");
}

TEST(summarize_command, days_follow_the_wearers_zone_across_a_25_hour_day) {
  insoled::test::temp_dir dir;
  const auto rec = dir.file("day.csv");
  ASSERT_EQ(
      run_insoled({"simulate", "day", "--hours", "3", "--group", "patient", "--seed", "3", "--out", rec}).exit_code, 0);
  // 23:00 local on 2026-10-24 in Berlin; clocks go back at 03:00 on the 25th.
  const auto r = run_insoled({"summarize", rec, "--tz", "Europe/Berlin", "--start", "2026-10-24T23:00", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["days"].size(), 2u);
  EXPECT_EQ(j["days"][0]["date"], "2026-10-24");
  EXPECT_EQ(j["days"][1]["date"], "2026-10-25");
  EXPECT_EQ(j["days"][1]["tz"], "Europe/Berlin");
  EXPECT_NEAR(j["days"][0]["coverage_s"].get<double>(), 3600, 1.0);
  EXPECT_NEAR(j["days"][1]["coverage_s"].get<double>(), 7200, 1.0);
}

TEST(summarize_command, a_bad_start_zone_or_set_is_a_usage_error_and_a_bad_file_a_failure) {
  insoled::test::temp_dir dir;
  const auto rec =
      dir.write("r.csv",
                "# height_m: "
                "1.7\nt_s,l_toe,l_met1,l_met5,l_mid,l_heel,r_toe,r_met1,r_met5,r_mid,r_heel\n0,1,1,1,1,1,1,1,1,1,1\n");
  for (const auto& [args, code] : std::vector<std::pair<std::vector<std::string>, int>>{
           {{"summarize", rec, "--tz", "UTC", "--start", "tomorrow"}, 2},
           {{"summarize", rec, "--tz", "Mars/Olympus_Mons"}, 2},
           {{"summarize", rec, "--tz", "UTC", "--set", "garbage"}, 2},
           {{"summarize", dir.write("bad.csv", "t_s,nope\n"), "--tz", "UTC"}, 1}}) {
    const auto r = run_insoled(args);
    EXPECT_EQ(r.exit_code, code) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("insoled summarize: ", 0), 0u) << r.err;
    if (code == 2) {
      EXPECT_NE(r.err.find("(see insoled summarize --help)"), std::string::npos) << r.err;
    }
  }
  const auto usage = run_insoled({"summarize", rec, "--method", "magic"});
  EXPECT_EQ(usage.exit_code, 2);
}

TEST(summarize_command, the_table_shows_each_start_with_its_utc_offset) {
  insoled::test::temp_dir dir;
  const auto rec = dir.file("day.csv");
  ASSERT_EQ(run_insoled({"simulate", "day", "--hours", "0.05", "--seed", "3", "--out", rec}).exit_code, 0);
  // 02:30 happens twice in Berlin on 2026-10-25: at 00:30Z (+02:00) and at 01:30Z (+01:00).
  const auto summer = run_insoled({"summarize", rec, "--tz", "Europe/Berlin", "--start", "2026-10-25T02:30:00+02:00"});
  const auto winter = run_insoled({"summarize", rec, "--tz", "Europe/Berlin", "--start", "2026-10-25T02:30:00+01:00"});
  ASSERT_EQ(summer.exit_code, 0) << summer.err;
  ASSERT_EQ(winter.exit_code, 0) << winter.err;
  EXPECT_NE(summer.out.find("\n2026-10-25T02:30:00.00+02:00 "), std::string::npos) << summer.out;
  EXPECT_NE(winter.out.find("\n2026-10-25T02:30:00.00+01:00 "), std::string::npos) << winter.out;
}

TEST(summarize_command, takes_rules_validity_and_zone_from_the_daemons_configuration) {
  insoled::test::temp_dir dir;
  const auto rec = dir.file("day.csv");
  ASSERT_EQ(
      run_insoled({"simulate", "day", "--hours", "0.5", "--group", "healthy", "--seed", "4", "--out", rec}).exit_code,
      0);
  const std::vector<std::string> base = {"summarize", rec, "--start", "2026-06-01T06:00:00Z", "--json"};
  auto summarize = [&](std::vector<std::string> extra) {
    auto args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = run_insoled(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out);
  };
  const auto defaults = summarize({"--tz", "UTC"});
  const auto file = dir.write("insoled.json", R"({
    // as the daemon reads it
    "wearer": {"time_zone": "Europe/Berlin"},
    "episodes": {"min_duration_s": {"standing": 60, "walking": 60, "off_feet": 60}, "merge_gap_s": 60},
    "summaries": {"valid_min_coverage_h": 0.25}
  })");
  const auto configured = summarize({"--config", file});
  ASSERT_EQ(defaults["days"].size(), 1u);
  ASSERT_EQ(configured["days"].size(), 1u);
  EXPECT_FALSE(defaults["days"][0]["valid"].get<bool>());  // half an hour of the default 10 h
  EXPECT_TRUE(configured["days"][0]["valid"].get<bool>());
  EXPECT_EQ(configured["days"][0]["tz"], "Europe/Berlin");
  EXPECT_LT(configured["episodes"].size(), defaults["episodes"].size());
  for (const auto& e : configured["episodes"]) {
    if (e["cut_short"].get<bool>()) continue;  // the last one ends with the recording
    EXPECT_GE(e["end_t_s"].get<double>() - e["start_t_s"].get<double>(), 60.0 - 1e-6) << e.dump();
  }
  // --set overrides the file, --tz the file's zone.
  const auto both = summarize({"--config", file, "--set", "summaries.valid_min_coverage_h=1", "--tz", "UTC"});
  EXPECT_FALSE(both["days"][0]["valid"].get<bool>());
  EXPECT_EQ(both["days"][0]["tz"], "UTC");
  EXPECT_EQ(both["episodes"].size(), configured["episodes"].size());
}

TEST(summarize_command, a_bad_configuration_value_is_its_exact_line) {
  insoled::test::temp_dir dir;
  const auto rec =
      dir.write("r.csv",
                "# height_m: "
                "1.7\nt_s,l_toe,l_met1,l_met5,l_mid,l_heel,r_toe,r_met1,r_met5,r_mid,r_heel\n0,1,1,1,1,1,1,1,1,1,1\n");
  const auto r = run_insoled({"summarize", rec, "--tz", "UTC", "--set", "episodes.merge_gap_s=99"});
  EXPECT_EQ(r.exit_code, 2);  // a bad --set is a usage error
  EXPECT_EQ(r.err,
            "insoled summarize: config: episodes.merge_gap_s must be between 0 and 60, got 99 (see insoled "
            "summarize --help)\n");
  const auto f = run_insoled(
      {"summarize", rec, "--tz", "UTC", "--config", dir.write("c.json", R"({"episodes": {"min_walking_steps": -1}})")});
  EXPECT_EQ(f.exit_code, 1);
  EXPECT_EQ(f.err, "insoled summarize: config: episodes.min_walking_steps must be between 0 and 1000, got -1\n");
}
