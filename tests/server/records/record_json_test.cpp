// The records a home sends up, read back by the hub (server/records/record_json.hpp): what
// activity_json.hpp writes reads back to the same record, and every field a peer gets wrong is
// refused with one line that names it.
#include "server/records/record_json.hpp"

#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "server/records/activity_json.hpp"

using namespace insoled;
using namespace insoled::server::records;
using nlohmann::json;

namespace {

core::episode walk() {
  core::episode e;
  e.st = core::state::walking;
  e.start_t_s = 1797459000.25;
  e.end_t_s = 1797459030.5;
  e.steps = 41;
  e.classifier = "ann";
  e.mean_confidence = 0.93;
  e.gap_s = 1.5;
  e.cut_short = false;
  e.faulty_sensors = 1u << 4 | 1u << 9;  // both heels
  return e;
}

core::daily_summary day() {
  core::daily_summary d;
  d.date = "2026-12-01";
  d.tz = "Europe/Berlin";
  d.coverage_s = 80000;
  d.valid = true;
  d.walking_s = 3600.5;
  d.standing_s = 7200;
  d.off_feet_s = 69199.5;
  d.walking_bouts = 12;
  d.bouts_lt10s = 3;
  d.bouts_10_30s = 4;
  d.bouts_30_60s = 3;
  d.bouts_ge60s = 2;
  d.bout_median_s = 25.5;
  d.bout_p90_s = 200;
  d.bout_longest_s = 900;
  d.steps = 5200;
  d.cadence_spm = 86.7;
  d.sit_to_stand = 14;
  for (std::size_t h = 0; h < 24; ++h) d.walking_min_by_hour[h] = static_cast<double>(h % 5);
  return d;
}

// The reader's refusal of `j`, its message ("" when it was accepted).
template <typename Read>
std::string refusal(Read read, const json& j) {
  try {
    read(j);
  } catch (const record_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(record_json, what_activity_json_writes_reads_back_as_the_same_record) {
  const auto e = walk();
  const auto e_back = episode_from_json(episode_json(e));
  EXPECT_EQ(e_back.st, e.st);
  EXPECT_EQ(e_back.start_t_s, e.start_t_s);
  EXPECT_EQ(e_back.end_t_s, e.end_t_s);
  EXPECT_EQ(e_back.steps, e.steps);
  EXPECT_EQ(e_back.classifier, e.classifier);
  EXPECT_EQ(e_back.mean_confidence, e.mean_confidence);
  EXPECT_EQ(e_back.gap_s, e.gap_s);
  EXPECT_EQ(e_back.cut_short, e.cut_short);
  EXPECT_EQ(e_back.faulty_sensors, e.faulty_sensors);

  const auto g_back = gap_from_json(gap_json({100.5, 130.25}));
  EXPECT_EQ(g_back.start_t_s, 100.5);
  EXPECT_EQ(g_back.end_t_s, 130.25);

  const auto d = day();
  EXPECT_EQ(day_json(summary_from_json(day_json(d))), day_json(d));
}

TEST(record_json, an_episode_from_before_sensor_faults_were_detected_is_all_sound) {
  auto j = episode_json(walk());
  j.erase("faulty_sensors");
  EXPECT_EQ(episode_from_json(j).faulty_sensors, 0u);
}

TEST(record_json, every_wrong_field_is_refused_with_one_line_naming_it) {
  const auto ep = episode_json(walk());
  const auto with = [](json j, const char* key, json v) {
    j[key] = std::move(v);
    return j;
  };
  const auto without = [](json j, const char* key) {
    j.erase(key);
    return j;
  };
  const auto read_episode = [](const json& j) { return episode_from_json(j); };
  EXPECT_EQ(refusal(read_episode, json::array()), "episode: expected an object");
  EXPECT_EQ(refusal(read_episode, without(ep, "end_t_s")), "episode.end_t_s: missing");
  EXPECT_EQ(refusal(read_episode, with(ep, "state", "running")),
            "episode.state: expected standing, walking or off_feet");
  EXPECT_EQ(refusal(read_episode, with(ep, "start_t_s", "1000")), "episode.start_t_s: expected a number");
  EXPECT_EQ(refusal(read_episode, with(ep, "start_t_s", -1)), "episode.start_t_s: out of range");
  EXPECT_EQ(refusal(read_episode, with(ep, "end_t_s", 1797458999.0)), "episode.end_t_s: before start_t_s");
  EXPECT_EQ(refusal(read_episode, with(ep, "steps", 4.5)), "episode.steps: expected an integer");
  EXPECT_EQ(refusal(read_episode, with(ep, "steps", -3)), "episode.steps: out of range");
  EXPECT_EQ(refusal(read_episode, with(ep, "classifier", std::string(33, 'x'))), "episode.classifier: longer than 32");
  EXPECT_EQ(refusal(read_episode, with(ep, "mean_confidence", 1.5)), "episode.mean_confidence: out of range");
  EXPECT_EQ(refusal(read_episode, with(ep, "gap_s", 31.0)), "episode.gap_s: longer than the episode");
  EXPECT_EQ(refusal(read_episode, with(ep, "cut_short", 0)), "episode.cut_short: expected true or false");
  EXPECT_EQ(refusal(read_episode, with(ep, "faulty_sensors", json::array({"l_heel", "l_heel"}))),
            "episode.faulty_sensors: a sensor named twice");
  EXPECT_EQ(refusal(read_episode, with(ep, "faulty_sensors", json::array({"l_knee"}))),
            "episode.faulty_sensors: not a sensor name");
  EXPECT_EQ(refusal(read_episode, with(ep, "faulty_sensors", "l_heel")),
            "episode.faulty_sensors: expected up to 10 sensor names");

  const auto read_gap = [](const json& j) { return gap_from_json(j); };
  EXPECT_EQ(refusal(read_gap, json{{"start_t_s", 10.0}, {"end_t_s", 9.0}}), "gap.end_t_s: before start_t_s");
  EXPECT_EQ(refusal(read_gap, json{{"start_t_s", 10.0}, {"end_t_s", 1e12}}), "gap.end_t_s: out of range");

  const auto sum = day_json(day());
  const auto read_summary = [](const json& j) { return summary_from_json(j); };
  EXPECT_EQ(refusal(read_summary, with(sum, "date", "2026-02-30")), "summary.date: expected YYYY-MM-DD");
  EXPECT_EQ(refusal(read_summary, with(sum, "walking_s", 25 * 3600.0 + 1)), "summary.walking_s: out of range");
  EXPECT_EQ(refusal(read_summary, with(sum, "walking_min_by_hour", json::array({1, 2}))),
            "summary.walking_min_by_hour: expected 24 numbers");
  auto hours = sum;
  hours["walking_min_by_hour"][5] = 121;
  EXPECT_EQ(refusal(read_summary, hours), "summary.walking_min_by_hour[5]: expected minutes 0..120");
  EXPECT_EQ(refusal(read_summary, sum), "");
}
