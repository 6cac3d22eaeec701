#include "core/recording/recording_reader.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "core/recording/recording_writer.hpp"
#include "tests/core/recording/recording_test_text.hpp"

using namespace insoled::core;
using namespace insoled::core::test;

namespace {

recording read_text(const std::string& text) {
  std::istringstream in(text);
  return read_recording(in, "rec.csv");
}

}  // namespace

TEST(recording_reader, reads_the_protocol_example) {
  const auto rec = read_text(protocol_example);
  EXPECT_EQ(rec.name, "rec.csv");
  EXPECT_EQ(rec.header.version, 1);
  EXPECT_EQ(rec.header.subject, "S07");
  EXPECT_EQ(rec.header.group, "patient");
  EXPECT_EQ(rec.header.height_m, 1.67);
  EXPECT_EQ(rec.header.fs_hz, 100.0);
  EXPECT_TRUE(rec.header.has_state_column);
  EXPECT_TRUE(rec.header.extra.empty());
  ASSERT_EQ(rec.samples.size(), 2u);
  EXPECT_EQ(rec.samples[0].t_s, 0.0);
  EXPECT_EQ(rec.samples[0].force_n, (force_array{6.12, 9.80, 4.33, 3.10, 22.40, 5.95, 10.20, 4.01, 2.88, 21.70}));
  EXPECT_EQ(rec.samples[1].t_s, 0.01);
  EXPECT_EQ(rec.samples[1].force_n[r_heel], 21.74);
  EXPECT_EQ(rec.samples[1].reference, state::standing);
}

TEST(recording_reader, reads_rows_without_a_state_column_as_no_reference) {
  const auto rec = read_text(header_row_without_state + "0,1,2,3,4,5,6,7,8,9,10\n");
  EXPECT_FALSE(rec.header.has_state_column);
  ASSERT_EQ(rec.samples.size(), 1u);
  EXPECT_EQ(rec.samples[0].force_n[r_heel], 10.0);
  EXPECT_FALSE(rec.samples[0].reference);
}

TEST(recording_reader, reads_empty_state_fields_as_no_reference) {
  const auto rec = read_text(header_row_with_state +
                             "0,1,2,3,4,5,6,7,8,9,10,\n"
                             "0.01,1,2,3,4,5,6,7,8,9,10,1\n"
                             "0.02,1,2,3,4,5,6,7,8,9,10,2\n"
                             "0.03,1,2,3,4,5,6,7,8,9,10,\n");
  ASSERT_EQ(rec.samples.size(), 4u);
  EXPECT_FALSE(rec.samples[0].reference);
  EXPECT_EQ(rec.samples[1].reference, state::walking);
  EXPECT_EQ(rec.samples[2].reference, state::off_feet);
  EXPECT_FALSE(rec.samples[3].reference);
}

TEST(recording_reader, accepts_crlf_line_ends) {
  const auto rec = read_text(
      "# insole-recording: 1\r\n# subject: S1\r\n"
      "t_s,l_toe,l_met1,l_met5,l_mid,l_heel,r_toe,r_met1,r_met5,r_mid,r_heel,state\r\n"
      "0,1,2,3,4,5,6,7,8,9,10,\r\n"
      "0.01,1,2,3,4,5,6,7,8,9,10,1\r\n");
  EXPECT_EQ(rec.header.subject, "S1");
  EXPECT_TRUE(rec.header.has_state_column);
  ASSERT_EQ(rec.samples.size(), 2u);
  EXPECT_FALSE(rec.samples[0].reference);
  EXPECT_EQ(rec.samples[1].reference, state::walking);
}

TEST(recording_reader, keeps_unknown_keys_in_extra) {
  const auto rec =
      read_text("# insole-recording: 1\n# source: rig 3: left \n#site:lab\n# note:\n" + header_row_with_state);
  EXPECT_EQ(rec.header.extra,
            (std::map<std::string, std::string>{{"source", "rig 3: left"}, {"site", "lab"}, {"note", ""}}));
}

TEST(recording_reader, accepts_a_missing_final_newline) {
  const auto rec = read_text(header_row_with_state + "0,1,2,3,4,5,6,7,8,9,10,1");
  ASSERT_EQ(rec.samples.size(), 1u);
  EXPECT_EQ(rec.samples[0].reference, state::walking);
}

TEST(recording_reader, accepts_blank_lines_at_the_end) {
  EXPECT_EQ(read_text(protocol_example + "\n").samples.size(), 2u);
  EXPECT_EQ(read_text(protocol_example + "\r\n\n").samples.size(), 2u);
}

TEST(recording_reader, reads_a_header_without_samples_as_an_empty_recording) {
  EXPECT_TRUE(read_text("# insole-recording: 1\n" + header_row_with_state).samples.empty());
  EXPECT_TRUE(read_text(header_row_without_state).samples.empty());
}

TEST(recording_reader, reads_a_missing_version_line_as_version_1) {
  const auto rec = read_text(header_row_with_state);
  EXPECT_EQ(rec.header.version, 1);
  EXPECT_EQ(rec.header.fs_hz, 100.0);
  EXPECT_FALSE(rec.header.height_m);
}

TEST(recording_reader, accepts_exponents_and_negative_zero) {
  const auto rec = read_text(header_row_without_state + "1e-2,-0,2.5E1,3,4,5,6,7,8,9,10\n");
  EXPECT_EQ(rec.samples[0].t_s, 0.01);
  EXPECT_EQ(rec.samples[0].force_n[l_toe], 0.0);
  EXPECT_EQ(rec.samples[0].force_n[l_met1], 25.0);
}

TEST(recording_reader, streams_one_sample_at_a_time) {
  std::istringstream in(protocol_example);
  recording_reader reader(in, "rec.csv");
  ASSERT_TRUE(reader.read_header());
  EXPECT_EQ(reader.line(), 6u);
  EXPECT_EQ(reader.header().subject, "S07");
  recorded_sample s;
  ASSERT_TRUE(reader.next(s));
  EXPECT_EQ(s.force_n[l_toe], 6.12);
  EXPECT_EQ(reader.line(), 7u);
  ASSERT_TRUE(reader.next(s));
  EXPECT_EQ(s.t_s, 0.01);
  EXPECT_FALSE(reader.next(s));
  EXPECT_FALSE(reader.error());
  EXPECT_FALSE(reader.next(s));
}

TEST(recording_reader, next_reads_the_header_when_not_asked_first) {
  std::istringstream in(protocol_example);
  recording_reader reader(in, "rec.csv");
  recorded_sample s;
  ASSERT_TRUE(reader.next(s));
  EXPECT_EQ(reader.header().group, "patient");
}

TEST(recording_reader, reports_the_error_with_file_line_and_column) {
  std::istringstream in(header_row_with_state + "0,1,2,abc,4,5,6,7,8,9,10,\n");
  recording_reader reader(in, "dir/rec.csv");
  recorded_sample s;
  EXPECT_FALSE(reader.next(s));
  ASSERT_TRUE(reader.error());
  EXPECT_EQ(reader.error()->file, "dir/rec.csv");
  EXPECT_EQ(reader.error()->line, 2u);
  EXPECT_EQ(reader.error()->column, 7u);
  EXPECT_EQ(reader.error()->message, "expected a number for l_met5, got \"abc\"");
  EXPECT_EQ(reader.error()->what(), "dir/rec.csv:2:7: expected a number for l_met5, got \"abc\"");
  EXPECT_FALSE(reader.next(s));
}

TEST(recording_reader, read_recording_throws_the_structured_error) {
  try {
    read_text(header_row_with_state + "0,1,2,3,4,5,6,7,8,9,10,7\n");
    FAIL() << "no exception";
  } catch (const recording_format_error& e) {
    EXPECT_EQ(e.error().line, 2u);
    EXPECT_EQ(e.error().column, 24u);
    EXPECT_STREQ(e.what(), "rec.csv:2:24: expected state 0, 1, 2 or empty, got \"7\"");
  }
}

TEST(recording_reader, names_a_file_that_cannot_be_opened) {
  try {
    read_recording("/nonexistent/rec.csv");
    FAIL() << "no exception";
  } catch (const recording_format_error& e) {
    EXPECT_EQ(e.error().line, 0u);
    EXPECT_STREQ(e.what(), "/nonexistent/rec.csv: expected a readable file, got \"No such file or directory\"");
  }
}

TEST(recording_reader, names_a_directory_given_as_a_file) {
  const auto dir = std::filesystem::temp_directory_path().string();
  try {
    read_recording(dir);
    FAIL() << "no exception";
  } catch (const recording_format_error& e) {
    EXPECT_EQ(e.what(), dir + ": expected a readable file, got a directory");
  }
}

TEST(recording_reader, reads_every_real_recording) {
  const std::filesystem::path root = INSOLED_SHARED_DIR "/data/real";
  ASSERT_TRUE(std::filesystem::is_directory(root)) << root;
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (entry.path().extension() != ".csv") continue;
    SCOPED_TRACE(entry.path().string());
    ++files;
    recording rec;
    ASSERT_NO_THROW(rec = read_recording(entry.path().string()));
    std::ifstream in(entry.path());
    std::size_t lines = 0;
    for (std::string l; std::getline(in, l);) ++lines;
    EXPECT_EQ(rec.samples.size() + 7, lines);  // six comment lines and the header row
    EXPECT_TRUE(rec.header.has_state_column);
    EXPECT_TRUE(rec.header.height_m);
    EXPECT_EQ(rec.header.fs_hz, 100.0);
    EXPECT_TRUE(rec.header.group == "healthy" || rec.header.group == "patient");
    EXPECT_EQ(rec.header.extra.count("source"), 1u);
  }
  EXPECT_GE(files, 23);
}

TEST(recording_reader, read_header_keeps_its_answer_after_a_bad_row) {
  std::istringstream in(header_row_with_state + "x\n");
  recording_reader reader(in, "rec.csv");
  ASSERT_TRUE(reader.read_header());
  recorded_sample s;
  EXPECT_FALSE(reader.next(s));
  EXPECT_TRUE(reader.error());
  EXPECT_TRUE(reader.read_header());
}

TEST(recording_reader, mutated_files_read_or_fail_with_a_position_inside_the_text) {
  std::mt19937 rng(3);
  const std::string base = protocol_example + "0.02,1,2,3,4,5,6,7,8,9,10,\r\n";
  const std::string alphabet = "#:,.-+e0123456789\r\n \t\"x";
  for (int trial = 0; trial < 2000; ++trial) {
    std::string text = base;
    for (int m = 0; m < 1 + trial % 4; ++m) {
      const auto at = rng() % text.size();
      switch (rng() % 3) {
        case 0: text[at] = alphabet[rng() % alphabet.size()]; break;
        case 1: text.erase(at, 1 + rng() % 3); break;
        default: text.insert(at, 1, static_cast<char>(rng() % 256)); break;
      }
    }
    std::istringstream in(text);
    recording_reader reader(in, "m.csv");
    recorded_sample s;
    while (reader.next(s)) {
    }
    if (!reader.error()) continue;
    const auto& e = *reader.error();
    const auto lines = static_cast<std::uint64_t>(std::count(text.begin(), text.end(), '\n'));
    ASSERT_GE(e.line, 1u) << e.what();
    ASSERT_LE(e.line, lines + 1) << e.what();
    ASSERT_GE(e.column, 1u) << e.what();
    ASSERT_FALSE(e.message.empty());
  }
}

TEST(recording_reader, keeps_the_start_header_and_writes_it_back) {
  const auto rec = read_text("# start: 2026-12-16T09:00:00.5+01:00\n" + std::string(header_row_with_state));
  EXPECT_EQ(rec.header.start, "2026-12-16T09:00:00.5+01:00");
  EXPECT_TRUE(read_text(std::string(header_row_with_state)).header.start.empty());
  std::ostringstream out;
  recording_writer w(out);
  w.write_header(rec.header);
  w.flush();
  EXPECT_NE(out.str().find("# start: 2026-12-16T09:00:00.5+01:00\n"), std::string::npos) << out.str();
}
