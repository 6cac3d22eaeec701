#include "config/model_file.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/temp_dir.hpp"

using namespace insoled;

namespace {

core::model sample_model() {
  core::model m;
  m.group = "patient";
  m.factors.window_n = 12;
  m.factors.lowpass_hz = 3.5;
  m.off_feet = {71.5, 0.25};
  m.off_feet.learn_blocks = 600;
  m.tam = {9.25, 10.5};
  m.cop_w_threshold_deg_s = 212.125;
  m.ann.input_scale.fill(2.0);
  m.ann.input_scale[9] = 1234.5;
  m.ann.w1 = Eigen::MatrixXd::Zero(20, 10);
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 10; ++i) m.ann.w1(j, i) = 0.1 * j - 0.37 * i + 1e-17;
  m.ann.b1 = Eigen::VectorXd::LinSpaced(20, -1, 1);
  m.ann.w2 = Eigen::VectorXd::LinSpaced(20, 2, -3);
  m.ann.b2 = -0.3;
  m.ann_filter = {0.2, 2, 60, 10};
  m.cop_w_factors = m.factors;
  m.cop_w_factors.lowpass_hz = 2.5;
  m.cop_w_factors.window_n = 14;
  m.provenance.seed = 7;
  m.provenance.test_fraction = 0.25;
  m.provenance.date_utc = "2026-12-13T12:00:00Z";
  m.provenance.data = {"cohort/"};
  m.provenance.test_recordings = {"a.csv"};
  core::model_report r;
  r.data = "test";
  r.method = "ann";
  r.filtered = true;
  r.result.standing = 0.99;
  r.result.walking = 0.98;
  r.result.mean = 0.985;
  r.result.off_feet = std::nan("");
  r.result.delay_start_ms = {3.5, 2.0, 4};
  r.result.samples = 1000;
  m.provenance.reports.push_back(r);
  return m;
}

std::string message_of(const std::string& text) {
  try {
    config::parse_model(text, "m.json");
  } catch (const config::model_file_error& e) {
    return e.what();
  }
  return "(no error)";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

}  // namespace

TEST(model_file, round_trip_keeps_every_value_exactly) {
  const auto m = sample_model();
  test::temp_dir dir;
  const auto path = dir.file("model.json");
  config::save_model(m, path);
  const auto back = config::load_model(path);
  EXPECT_EQ(back.group, "patient");
  EXPECT_EQ(back.factors.window_n, 12u);
  EXPECT_EQ(back.factors.lowpass_hz, 3.5);
  EXPECT_EQ(back.off_feet.standing_load_n, 71.5);
  EXPECT_EQ(back.off_feet.learn_blocks, 600u);
  EXPECT_EQ(back.tam.right_th_n, 10.5);
  EXPECT_EQ(back.cop_w_threshold_deg_s, 212.125);
  EXPECT_EQ(back.ann.w1, m.ann.w1);
  EXPECT_EQ(back.ann.b1, m.ann.b1);
  EXPECT_EQ(back.ann.w2, m.ann.w2);
  EXPECT_EQ(back.ann.input_scale, m.ann.input_scale);
  EXPECT_EQ(back.ann_filter.min_duration_samples, 2u);
  EXPECT_EQ(back.ann_filter.bridge_samples, 60u);
  EXPECT_EQ(back.ann_filter.bridge_confirm_samples, 10u);
  EXPECT_EQ(back.tam_filter.bridge_samples, 0u);
  EXPECT_EQ(back.cop_w_factors.lowpass_hz, 2.5);
  EXPECT_EQ(back.cop_w_factors.window_n, 14u);
  EXPECT_EQ(back.provenance.seed, 7u);
  ASSERT_EQ(back.provenance.reports.size(), 1u);
  EXPECT_EQ(back.provenance.reports[0].result.mean, 0.985);
  EXPECT_TRUE(std::isnan(back.provenance.reports[0].result.off_feet));
  EXPECT_EQ(back.provenance.reports[0].result.delay_start_ms.count, 4u);
}

TEST(model_file, a_missing_file_is_named) {
  try {
    config::load_model("/no/such/model.json");
    FAIL();
  } catch (const config::model_file_error& e) {
    EXPECT_STREQ(e.what(), "/no/such/model.json: cannot open the model file");
  }
}

TEST(model_file, each_problem_has_its_one_line_message) {
  const auto good = config::model_to_json(sample_model());
  EXPECT_EQ(message_of("{\"format\": ").rfind("m.json: not valid JSON: parse error at line 1, column 12: ", 0), 0u)
      << message_of("{\"format\": ");
  // Found by fuzzing: a number beyond a double escaped parse_model as nlohmann's out_of_range.
  EXPECT_EQ(message_of("{\"format\": 1e999}"), "m.json: not valid JSON: number overflow parsing '1e999'");
  EXPECT_EQ(message_of("[1, 2]"), "m.json: top level: expected an object, got array");
  EXPECT_EQ(message_of("{\"format\": \"other\"}"),
            "m.json: format: expected \"insoled-model\", this is not a model file");
  EXPECT_EQ(message_of(replaced(good, "\"version\": 1", "\"version\": 2")),
            "m.json: version: this is a version 2 model file; this build reads version 1");
  EXPECT_EQ(message_of(replaced(good, "\"group\"", "\"grup\"")), "m.json: group: missing");
  EXPECT_EQ(message_of(replaced(good, "\"b2\": -0.3", "\"b2\": \"x\"")),
            "m.json: ann.b2: expected a number, got string");
  EXPECT_EQ(message_of(replaced(good, "\"input_scale\": [\n   2.0,", "\"input_scale\": [")),
            "m.json: ann.input_scale: expected 10 numbers, got 9");
  EXPECT_EQ(message_of(replaced(good, "\"window_n\": 12", "\"window_n\": 0")),
            "m.json: factors.window_n: expected a whole number between 1 and 1000, got 0");
  for (const auto& e : {message_of("{\"format\": "), message_of(replaced(good, "\"version\": 1", "\"version\": 2"))})
    EXPECT_EQ(e.find('\n'), std::string::npos);
}

TEST(model_file, a_wrong_number_of_hidden_nodes_is_a_shape_error) {
  auto m = sample_model();
  m.ann.w1 = Eigen::MatrixXd::Zero(19, 10);
  EXPECT_EQ(message_of(config::model_to_json(m)),
            "m.json: ann.w1: expected 20 rows (hidden nodes) of 10 numbers, got 19 rows");
  m.ann.w1 = Eigen::MatrixXd::Zero(20, 9);
  EXPECT_EQ(message_of(config::model_to_json(m)), "m.json: ann.w1[0]: expected 10 numbers, got 9");
}

TEST(model_file, files_from_before_the_bridge_and_the_cop_w_factors_still_load) {
  // All three were added within version 1: absent, no bridge, COP_W reads the model's factors
  // and the off-feet rule keeps the cohort's load.
  auto j = nlohmann::json::parse(config::model_to_json(sample_model()));
  ASSERT_EQ(j["off_feet"].erase("learn_blocks"), 1u);
  for (const char* method : {"tam", "cop_w", "ann"})
    for (const char* key : {"bridge_samples", "bridge_confirm_samples"})
      ASSERT_EQ(j["post_filters"][method].erase(key), 1u);
  ASSERT_EQ(j["cop_w"].erase("factors"), 1u);
  const auto m = config::parse_model(j.dump(), "m.json");
  EXPECT_EQ(m.ann_filter.bridge_samples, 0u);
  EXPECT_EQ(m.ann_filter.bridge_confirm_samples, 0u);
  EXPECT_EQ(m.ann_filter.min_duration_samples, 2u);
  EXPECT_EQ(m.cop_w_factors, m.factors);
  EXPECT_EQ(m.cop_w_threshold_deg_s, 212.125);
  EXPECT_EQ(m.off_feet.learn_blocks, 0u);
}

TEST(model_file, a_bridge_longer_than_ten_seconds_and_a_bad_cop_w_low_pass_are_refused) {
  const auto good = config::model_to_json(sample_model());
  EXPECT_EQ(message_of(replaced(good, "\"bridge_samples\": 60", "\"bridge_samples\": 1001")),
            "m.json: post_filters.ann.bridge_samples: expected at most 1000");
  EXPECT_EQ(message_of(replaced(good, "\"lowpass_hz\": 2.5", "\"lowpass_hz\": 50")),
            "m.json: cop_w.factors.lowpass_hz: expected 0 (off) or a cut-off below fs/2 = 50 Hz");
  EXPECT_EQ(message_of(replaced(good, "\"learn_blocks\": 600", "\"learn_blocks\": 86401")),
            "m.json: off_feet.learn_blocks: expected at most 86400 (a day of 1 s blocks)");
}

// A post_filters field added after the first model files: set on `method` it round-trips and
// leaves the other methods at 0, a file without it (an older one) reads 0, and above 1000 it is
// refused with its path.
namespace {
void expect_added_post_filter_field(const std::string& field, std::size_t core::post_filter_params::*member,
                                    core::post_filter_params core::model::*set,
                                    core::post_filter_params core::model::*other, const std::string& method) {
  auto m = sample_model();
  m.*set.*member = 60;
  const auto back = config::parse_model(config::model_to_json(m), "m.json");
  EXPECT_EQ(back.*set.*member, 60u) << field;
  EXPECT_EQ(back.*other.*member, 0u) << field;
  auto j = nlohmann::json::parse(config::model_to_json(m));
  for (const char* each : {"tam", "cop_w", "ann"}) ASSERT_EQ(j["post_filters"][each].erase(field), 1u) << field;
  EXPECT_EQ(config::parse_model(j.dump(), "m.json").*set.*member, 0u) << field;
  j["post_filters"][method][field] = 1001;
  EXPECT_EQ(message_of(j.dump()), "m.json: post_filters." + method + "." + field + ": expected at most 1000");
}
}  // namespace

TEST(model_file, the_stop_advance_round_trips_and_is_none_in_older_files) {
  expect_added_post_filter_field("stop_advance_samples", &core::post_filter_params::stop_advance_samples,
                                 &core::model::cop_w_filter, &core::model::ann_filter, "cop_w");
}

TEST(model_file, the_step_veto_round_trips_and_is_none_in_older_files) {
  expect_added_post_filter_field("step_veto_samples", &core::post_filter_params::step_veto_samples,
                                 &core::model::ann_filter, &core::model::tam_filter, "ann");
}

TEST(model_file, the_step_gate_round_trips_and_is_none_in_older_files) {
  expect_added_post_filter_field("step_gate_back_samples", &core::post_filter_params::step_gate_back_samples,
                                 &core::model::tam_filter, &core::model::cop_w_filter, "tam");
  expect_added_post_filter_field("step_gate_ahead_samples", &core::post_filter_params::step_gate_ahead_samples,
                                 &core::model::ann_filter, &core::model::cop_w_filter, "ann");
}

TEST(model_file, the_anns_augmentation_is_kept_and_may_be_absent) {
  auto m = sample_model();
  core::ann_augmentation_record a;
  a.grf_gain_spread = 0.4;
  a.forces.sensor_gain_spread = 0.5;
  a.forces.offset_max_n = 1.25;
  a.forces.dead_sensor_chance = 0.1;
  a.forces.stuck_sensor_chance = 0.2;
  a.forces.noise_sd_n = 0.3;
  a.share = 0.5;
  a.adds = true;
  m.provenance.ann_augmentation = a;
  const auto back = config::parse_model(config::model_to_json(m), "m.json");
  ASSERT_TRUE(back.provenance.ann_augmentation.has_value());
  EXPECT_EQ(*back.provenance.ann_augmentation, a);
  // Files from before it was recorded: unknown, not "none".
  auto j = nlohmann::json::parse(config::model_to_json(m));
  ASSERT_EQ(j["provenance"].erase("ann_augmentation"), 1u);
  EXPECT_FALSE(config::parse_model(j.dump(), "m.json").provenance.ann_augmentation.has_value());
  // Files from before stuck sensors were an augmentation: none stuck.
  j = nlohmann::json::parse(config::model_to_json(m));
  ASSERT_EQ(j["provenance"]["ann_augmentation"].erase("stuck_sensor_chance"), 1u);
  EXPECT_EQ(config::parse_model(j.dump(), "m.json").provenance.ann_augmentation->forces.stuck_sensor_chance, 0);
  j["provenance"]["ann_augmentation"]["stuck_sensor_chance"] = "high";
  EXPECT_EQ(message_of(j.dump()),
            "m.json: provenance.ann_augmentation.stuck_sensor_chance: expected a number, got string");
  j["provenance"]["ann_augmentation"] = {{"share", 0.5}};
  EXPECT_EQ(message_of(j.dump()), "m.json: provenance.ann_augmentation.grf_gain_spread: missing");
}

TEST(model_file, every_field_out_of_range_or_of_an_unknown_name_is_refused_with_its_key) {
  auto j = nlohmann::json::parse(config::model_to_json(sample_model()));
  const auto with = [&](const std::function<void(nlohmann::json&)>& change) {
    auto k = j;
    change(k);
    return message_of(k.dump());
  };
  EXPECT_EQ(with([](auto& k) { k["factors"]["window_n"] = 1e12; }),
            "m.json: factors.window_n: expected a whole number between 1 and 1000, got 1000000000000.0");
  EXPECT_EQ(with([](auto& k) { k["factors"]["window_n"] = 100000000; }),
            "m.json: factors.window_n: expected a whole number between 1 and 1000, got 100000000");
  EXPECT_EQ(with([](auto& k) { k["off_feet"]["fraction"] = 5; }),
            "m.json: off_feet.fraction: expected a number between 0 and 1, got 5");
  EXPECT_EQ(with([](auto& k) { k["tam"]["left_th_n"] = -3; }),
            "m.json: tam.left_th_n: expected a number between 0 and 1023500, got -3");
  EXPECT_EQ(
      with([](auto& k) { k["post_filters"]["ann"]["min_duration_samples"] = 1000000000; }),
      "m.json: post_filters.ann.min_duration_samples: expected a whole number between 1 and 1000, got 1000000000");
  EXPECT_EQ(with([](auto& k) { k["ann"]["inputs"] = {"x"}; }).rfind("m.json: ann.inputs: expected [\"", 0), 0u);
  EXPECT_EQ(with([](auto& k) { k["group"] = "alien"; }),
            "m.json: group: expected \"healthy\", \"patient\" or \"mixed\", got \"alien\"");
  EXPECT_EQ(with([](auto& k) { k["cop_w"]["threshold_deg_s"] = 1e9; }),
            "m.json: cop_w.threshold_deg_s: expected a number between 0 and 100000, got 1000000000.0");
}
