// train, evaluate, importance and apen end to end on small constructed recordings.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include <gtest/gtest.h>

#include "core/recording/recording_writer.hpp"
#include "tests/support/process.hpp"
#include "tests/support/synthetic_gait.hpp"

using insoled::test::run_insoled;
namespace fs = std::filesystem;

namespace {

// Eight labelled recordings in a fresh folder, removed at the end of the test suite.
class classifier_commands : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("insoled_cli_cls_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "recs");
    for (int i = 0; i < 8; ++i) {
      insoled::test::gait_shape g;
      g.noise_seed = static_cast<unsigned>(i + 1);
      g.stride_s = 1.0 + 0.05 * (i % 3);
      insoled::core::write_recording((dir_ / "recs" / ("t" + std::to_string(i) + ".csv")).string(),
                                     insoled::test::synthetic_gait(g, "t" + std::to_string(i)));
    }
    model_ = (dir_ / "model.json").string();
    const auto r =
        run_insoled({"train", "--out", model_, "--seed", "3", "--max-epochs", "5", (dir_ / "recs").string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    train_out_ = r.out;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static inline fs::path dir_;
  static inline std::string model_, train_out_;
};

std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

TEST_F(classifier_commands, train_writes_the_model_and_prints_the_report) {
  EXPECT_TRUE(fs::exists(model_));
  EXPECT_NE(train_out_.find("trained on 8 recordings"), std::string::npos) << train_out_;
  EXPECT_NE(train_out_.find("tam    none (paper)"), std::string::npos) << train_out_;
  EXPECT_NE(train_out_.find("ann"), std::string::npos);
}

TEST_F(classifier_commands, evaluate_json_has_every_method_and_the_counts) {
  const auto r = run_insoled({"evaluate", "--model", model_, "--json", (dir_ / "recs").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(lines(r.out), 1u);
  for (const char* key : {"\"methods\":{", "\"tam\":{", "\"cop_w\":{", "\"ann\":{", "\"delay_start_ms\":{",
                          "\"delay_stop_ms\":{", "\"missed\":", "\"recordings\":8", "\"samples\":9600"})
    EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
}

TEST_F(classifier_commands, evaluate_one_method_as_a_table) {
  const auto r = run_insoled(
      {"evaluate", "--model", model_, "--method", "cop_w", "--unfiltered", (dir_ / "recs" / "t0.csv").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("cop_w  none (paper)"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("\nann "), std::string::npos) << r.out;
}

TEST_F(classifier_commands, importance_lists_every_input) {
  const auto r = run_insoled({"importance", "--model", model_});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"GRF", "COP_X", "COP_gradient", "COP_dot", "COP_W"})
    EXPECT_NE(r.out.find(name), std::string::npos);
}

TEST_F(classifier_commands, apen_prints_the_factor_table_and_the_surrogates) {
  const auto r = run_insoled({"apen", "--m", "2", "--r", "0.2", (dir_ / "recs" / "t1.csv").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("COP_dot"), std::string::npos);
  EXPECT_NE(r.out.find("surrogate"), std::string::npos);
}

TEST_F(classifier_commands, classify_prints_every_samples_state_and_reference) {
  const auto rec = (dir_ / "recs" / "t0.csv").string();
  const auto r = run_insoled({"classify", "--model", model_, "--method", "tam", rec});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t_s,state,reference");
  std::size_t rows = 0, agree = 0;
  while (std::getline(in, line)) {
    ++rows;
    ASSERT_EQ(line.size() - line.find(','), 4u) << line;  // ",S,R": one-digit state and label
    const char state = line[line.size() - 3], reference = line.back();
    ASSERT_TRUE(state >= '0' && state <= '2') << line;
    agree += state == reference;
  }
  EXPECT_EQ(rows, 1200u);  // 12 s at 100 Hz, one row each
  // TAM with its post-filter on the constructed gait: most samples as labelled, not all (the
  // filter is late at each transition).
  EXPECT_GT(agree, 1100u);
  EXPECT_LT(agree, 1200u);
}

TEST_F(classifier_commands, usage_errors_are_one_line_and_exit_2) {
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"train", (dir_ / "recs").string()},  // no --out
           {"evaluate", "--model", model_, "--method", "svm", (dir_ / "recs").string()},
           {"train", "--out", "x.json", "--test-fraction", "2", (dir_ / "recs").string()},
           {"importance"},
           {"classify", "--model", model_, "--method", "all", (dir_ / "recs" / "t0.csv").string()},
           {"apen", "--m", "x", (dir_ / "recs").string()}}) {
    const auto r = run_insoled(args);
    EXPECT_EQ(r.exit_code, 2) << args[0] << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
  }
}

TEST_F(classifier_commands, bad_files_are_one_clear_line_and_exit_1) {
  const auto bad_model = (dir_ / "bad.json").string();
  std::ofstream(bad_model) << "{\"format\": \"insoled-model\", \"version\": 9}";
  const auto bad_rec = (dir_ / "bad.csv").string();
  std::ofstream(bad_rec) << "t_s,l_toe\n0,1\n";
  struct expectation {
    std::vector<std::string> args;
    std::string message;
  };
  for (const auto& e : std::vector<expectation>{
           {{"importance", "--model", bad_model}, "version 9 model file"},
           {{"importance", "--model", (dir_ / "none.json").string()}, "cannot open the model file"},
           {{"evaluate", "--model", model_, bad_rec}, "bad.csv:1:"},
           {{"classify", "--model", model_, bad_rec}, "bad.csv:1:"},
           {{"evaluate", "--model", model_, (dir_ / "missing.csv").string()}, "no such file or folder"}}) {
    const auto r = run_insoled(e.args);
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find(e.message), std::string::npos) << r.err;
  }
}

namespace {

TEST(train_command, an_unwritable_model_file_is_refused_before_the_recordings_are_read) {
  // The recordings do not exist either: the error is about --out, so it came first.
  const auto r = run_insoled({"train", "--out", "/nonexistent-dir/model.json", "/nonexistent-recordings"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("/nonexistent-dir/model.json: cannot write the model file (No such file or directory)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("nonexistent-recordings"), std::string::npos) << r.err;
}

TEST(train_command, help_shows_ranges_and_defaults_as_numbers_without_cli11_type_text) {
  const auto r = run_insoled({"train", "--help"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* artefact : {"FLOAT:FLOAT", "INT in [", "{false}", "80/280"})
    EXPECT_EQ(r.out.find(artefact), std::string::npos) << artefact << " in\n" << r.out;
  // The defaults are read from the training options, not copied by hand.
  EXPECT_NE(r.out.find("(0..0.9, default 0.2857)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(1..1000, default 10)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--no-class-balance"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"mixed\" when they differ"), std::string::npos) << r.out;
}

}  // namespace
