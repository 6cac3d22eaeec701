// The cleaning rules and the summaries' validity from the configuration: each key, set in a file
// or by --set, changes what the episode builder and the day summarizer make of the same stream.
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "config/config_loader.hpp"
#include "core/daily/activity_record.hpp"
#include "tests/core/daily/episode_stream.hpp"
#include "tests/support/temp_dir.hpp"

using namespace insoled;
using core::state;
using test::episode_stream;

namespace {

core::activity_record record_of(const std::vector<core::classified_sample>& samples, const config::daemon_config& c) {
  core::record_builder b(c.episodes, "test");
  for (const auto& s : samples) b.push(s);
  return b.finish(core::time_zone::utc(), c.summaries);
}

struct key_case {
  std::string key;   // dotted
  std::string json;  // the same setting as a file
  std::string value;
  std::vector<core::classified_sample> samples;
  std::size_t default_episodes;
  std::size_t configured_episodes;
};

std::vector<key_case> key_cases() {
  std::vector<key_case> out;
  auto add = [&](std::string key, std::string json, std::string value, episode_stream& s, std::size_t d,
                 std::size_t c) {
    out.push_back({std::move(key), std::move(json), std::move(value), s.samples(), d, c});
  };
  {  // a 3.5 s stop inside a walk: absorbed (needs 4 s), its own episode from 3.2 s
    episode_stream s;
    s.run(state::walking, 20).run(state::standing, 3.5).run(state::walking, 20);
    add("episodes.min_duration_s.standing", R"({"episodes": {"min_duration_s": {"standing": 3.2}}})", "3.2", s, 1, 3);
  }
  {  // a 3.5 s walk between stops: a bout (needs 3 s), absorbed when 4 s are needed
    episode_stream s;
    s.run(state::standing, 20).run(state::walking, 3.5).run(state::standing, 20);
    add("episodes.min_duration_s.walking", R"({"episodes": {"min_duration_s": {"walking": 4}}})", "4", s, 3, 1);
  }
  {  // 4.5 s off feet between two stands: absorbed (needs 5 s), a sit from 4 s
    episode_stream s;
    s.run(state::standing, 20).run(state::off_feet, 4.5).run(state::standing, 20);
    add("episodes.min_duration_s.off_feet", R"({"episodes": {"min_duration_s": {"off_feet": 4}}})", "4", s, 1, 3);
  }
  {  // a 4.5 s stop inside a walk: a stop (needs max(4, 3) s), a pause when the merge gap is 5 s
    episode_stream s;
    s.run(state::walking, 20).run(state::standing, 4.5).run(state::walking, 20);
    add("episodes.merge_gap_s", R"({"episodes": {"merge_gap_s": 5}})", "5", s, 3, 1);
  }
  {  // 0.3 s of walking inside a 4.5 s stop: a flicker (settle 0.5 s), the end of the stop at 0.2 s
    episode_stream s;
    s.run(state::walking, 20)
        .run(state::standing, 2)
        .run(state::walking, 0.3)
        .run(state::standing, 2.5)
        .run(state::walking, 20);
    add("episodes.settle_s", R"({"episodes": {"settle_s": 0.2}})", "0.2", s, 3, 1);
  }
  {  // a 5 s walk of about 10 heel strikes: a bout, not when 20 strikes are needed
    episode_stream s;
    s.run(state::standing, 20).run(state::walking, 5).run(state::standing, 20);
    add("episodes.min_walking_steps", R"({"episodes": {"min_walking_steps": 20}})", "20", s, 3, 1);
  }
  {  // a 5 s hole: ends the stand (more than 3 s), inside it when 10 s are allowed
    episode_stream s;
    s.run(state::standing, 20).hole(5).run(state::standing, 20);
    add("episodes.max_gap_inside_s", R"({"episodes": {"max_gap_inside_s": 10}})", "10", s, 2, 1);
  }
  return out;
}

}  // namespace

TEST(rules_config, each_cleaning_rule_key_changes_the_episodes) {
  test::temp_dir dir;
  const config::daemon_config defaults = config::load_config(std::nullopt);
  for (const auto& k : key_cases()) {
    const auto from_file = config::load_config(dir.write("c.json", k.json));
    const auto from_set = config::load_config(std::nullopt, {k.key + "=" + k.value});
    EXPECT_EQ(record_of(k.samples, defaults).episodes.size(), k.default_episodes) << k.key << " (default)";
    EXPECT_EQ(record_of(k.samples, from_file).episodes.size(), k.configured_episodes) << k.key << " (file)";
    EXPECT_EQ(record_of(k.samples, from_set).episodes.size(), k.configured_episodes) << k.key << " (--set)";
  }
}

TEST(rules_config, valid_min_coverage_h_decides_which_days_are_valid) {
  test::temp_dir dir;
  episode_stream s;
  s.run(state::standing, 3600);  // one hour of data
  const auto defaults = record_of(s.samples(), config::load_config(std::nullopt));
  const auto half_hour = record_of(
      s.samples(), config::load_config(dir.write("c.json", R"({"summaries": {"valid_min_coverage_h": 0.5}})")));
  const auto two_hours =
      record_of(s.samples(), config::load_config(std::nullopt, {"summaries.valid_min_coverage_h=2"}));
  ASSERT_EQ(defaults.days.size(), 1u);
  EXPECT_FALSE(defaults.days[0].valid);  // 10 h needed
  ASSERT_EQ(half_hour.days.size(), 1u);
  EXPECT_TRUE(half_hour.days[0].valid);
  ASSERT_EQ(two_hours.days.size(), 1u);
  EXPECT_FALSE(two_hours.days[0].valid);
}
