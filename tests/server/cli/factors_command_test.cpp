// `insoled factors` end to end: the built binary on recordings written to a temp dir.
#include <charconv>
#include <sstream>

#include <gtest/gtest.h>

#include "config/model_file.hpp"
#include "core/recording/recording_reader.hpp"
#include "core/signal/factors.hpp"
#include "tests/support/process.hpp"
#include "tests/support/temp_dir.hpp"

using namespace insoled;
using insoled::test::run_insoled;

namespace {

const std::string header =
    "# insole-recording: 1\n# height_m: 1.70\n# fs_hz: 100\n"
    "t_s,l_toe,l_met1,l_met5,l_mid,l_heel,r_toe,r_met1,r_met5,r_mid,r_heel,state\n";

std::vector<std::vector<double>> parse_csv(const std::string& text, std::string& first_line) {
  std::istringstream in(text);
  std::getline(in, first_line);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    const char* p = line.data();
    const char* end = p + line.size();
    while (p < end) {
      double v = 0;
      p = std::from_chars(p, end, v).ptr;
      row.push_back(v);
      if (p < end && *p == ',') ++p;
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

TEST(factors_command, prints_the_factor_stream_exactly_with_the_documented_header) {
  test::temp_dir dir;
  std::string body = header;
  for (int k = 0; k < 300; ++k) {
    const int t = k < 150 ? k : k + 3;  // a gap of three samples
    body += std::to_string(t / 100) + "." + (t % 100 < 10 ? "0" : "") + std::to_string(t % 100);
    for (int i = 0; i < 10; ++i) body += "," + std::to_string((k * 7 + i * 13) % 40) + ".25";
    body += k % 3 == 0 ? ",\n" : ",1\n";
  }
  const auto path = dir.write("rec.csv", body);
  const auto r = run_insoled({"factors", path, "--window", "5", "--lowpass", "6"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string first;
  const auto rows = parse_csv(r.out, first);
  EXPECT_EQ(first, "t_s,GRF,COP_X,COP_Y,COP_LX,COP_RX,COP_LY,COP_RY,COP_gradient,COP_dot,COP_W");

  const auto rec = core::read_recording(path);
  core::factor_params p;
  p.window_n = 5;
  p.lowpass_hz = 6;
  const auto expected = core::compute_factors(rec, p);
  ASSERT_EQ(rows.size(), expected.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& e = expected[i];
    const std::vector<double> want = {rec.samples[i].t_s, e.grf_n,         e.cop_x_m,    e.cop_y_m,
                                      e.cop_lx_m,         e.cop_rx_m,      e.cop_ly_m,   e.cop_ry_m,
                                      e.cop_gradient_deg, e.cop_dot_deg_s, e.cop_w_deg_s};
    ASSERT_EQ(rows[i], want) << "row " << i;
  }
  EXPECT_EQ(rows[150][9], 0.0) << "COP_dot restarts after the gap";
}

TEST(factors_command, a_recording_without_height_is_one_clear_error) {
  test::temp_dir dir;
  const auto path =
      dir.write("noheight.csv",
                "# insole-recording: "
                "1\nt_s,l_toe,l_met1,l_met5,l_mid,l_heel,r_toe,r_met1,r_met5,r_mid,r_heel\n0,1,1,1,1,1,1,1,1,1,1\n");
  const auto r = run_insoled({"factors", path});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "insoled factors: " + path + ": no height_m in the header; the factors need the sensor geometry\n");
}

TEST(factors_command, a_malformed_row_names_file_line_and_column) {
  test::temp_dir dir;
  const auto path = dir.write("bad.csv", header + "0.00,1,1,1,1,1,1,1,1,1,1,0\n0.01,1,1,abc,1,1,1,1,1,1,1,0\n");
  const auto r = run_insoled({"factors", path});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "insoled factors: " + path + ":6:10: expected a number for l_met5, got \"abc\"\n");
}

TEST(factors_command, bad_options_are_usage_errors) {
  test::temp_dir dir;
  const auto path = dir.write("rec.csv", header + "0.00,1,1,1,1,1,1,1,1,1,1,0\n");
  for (const auto& args : std::vector<std::vector<std::string>>{{"factors"},
                                                                {"factors", path, "--window", "0"},
                                                                {"factors", path, "--bogus"},
                                                                {"factors", path, "--lowpass", "-1"},
                                                                {"factors", dir.file("missing.csv")}}) {
    const auto r = run_insoled(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

TEST(factors_command, with_a_model_prints_the_factors_its_ann_reads_swing_zero_included) {
  test::temp_dir dir;
  // A walk with a 1 N preload on every sensor: the swing zero of the shipped model takes it off.
  std::string body = header;
  for (int k = 0; k < 600; ++k) {
    body += std::to_string(k / 100) + "." + (k % 100 < 10 ? "0" : "") + std::to_string(k % 100);
    const bool left_swing = (k / 50) % 2 == 0;
    for (int i = 0; i < 10; ++i) body += "," + std::to_string(((i < 5) == left_swing ? 0 : 8 + (k + i) % 5) + 1) + ".0";
    body += ",1\n";
  }
  const auto path = dir.write("rec.csv", body);
  const std::string model = std::string(INSOLED_SOURCE_DIR) + "/models/healthy.json";
  const auto r = run_insoled({"factors", path, "--model", model});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string first;
  const auto rows = parse_csv(r.out, first);
  const auto m = config::load_model(model);
  ASSERT_GT(m.factors.swing_zero_ratio, 0) << "the shipped model learns the swing zero";
  const auto rec = core::read_recording(path);
  const auto expected = core::compute_factors(rec, m.factors);
  const auto plain = core::compute_factors(rec, core::factor_params{});
  ASSERT_EQ(rows.size(), expected.size());
  for (std::size_t i = 0; i < rows.size(); ++i) ASSERT_EQ(rows[i][1], expected[i].grf_n) << "row " << i;
  EXPECT_LT(rows.back()[1], plain.back().grf_n - 5) << "the learnt preload is taken off the GRF";

  const auto both = run_insoled({"factors", path, "--model", model, "--window", "5"});
  EXPECT_EQ(both.exit_code, 2) << "--model excludes the factor options";
}
