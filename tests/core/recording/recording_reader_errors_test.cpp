// Each kind of malformed recording with the exact error it gets (file:line:column: message).
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "core/recording/recording_reader.hpp"
#include "tests/core/recording/recording_test_text.hpp"

using namespace insoled::core;
using namespace insoled::core::test;

namespace {

struct malformed_case {
  const char* legend;  // the test's name
  std::string text;
  std::string error;  // what() of the error, the file being "rec.csv"
};

const std::string h = header_row_with_state;
const std::string row0 = "0,1,2,3,4,5,6,7,8,9,10,0\n";

const malformed_case cases[] = {
    // before the header row
    {"empty_file", "", R"(rec.csv:1:1: expected "# insole-recording: 1" or the header row, got an empty file)"},
    {"only_comments", "# insole-recording: 1\n# subject: S\n", "rec.csv:3:1: expected the header row, got end of file"},
    {"only_a_newline", "\n", "rec.csv:1:1: expected the header row, got an empty line"},
    {"blank_line_before_header_row", "# insole-recording: 1\n\n" + h,
     "rec.csv:2:1: expected the header row, got an empty line"},
    {"byte_order_mark", "\xef\xbb\xbf# insole-recording: 1\n" + h,
     R"(rec.csv:1:1: expected UTF-8 text without a byte order mark, got "\xef\xbb\xbf")"},
    {"version_2", "# insole-recording: 2\n" + h, R"(rec.csv:1:21: expected insole-recording version 1, got "2")"},
    {"version_not_a_number", "# insole-recording: one\n" + h,
     R"(rec.csv:1:21: expected insole-recording version 1, got "one")"},
    {"unknown_group", "# group: control\n" + h, R"(rec.csv:1:10: expected group healthy or patient, got "control")"},
    {"height_not_a_number", "# height_m: tall\n" + h,
     R"(rec.csv:1:13: expected a height_m between 0.5 and 2.5 (metres), got "tall")"},
    {"height_with_unit", "# height_m: 1.75 m\n" + h,
     R"(rec.csv:1:13: expected a height_m between 0.5 and 2.5 (metres), got "1.75 m")"},
    {"height_negative", "# height_m: -1.7\n" + h,
     R"(rec.csv:1:13: expected a height_m between 0.5 and 2.5 (metres), got "-1.7")"},
    {"height_in_centimetres", "# height_m: 170\n" + h,
     R"(rec.csv:1:13: expected a height_m between 0.5 and 2.5 (metres), got "170")"},
    {"height_tiny", "# height_m: 1e-300\n" + h,
     R"(rec.csv:1:13: expected a height_m between 0.5 and 2.5 (metres), got "1e-300")"},
    {"height_empty", "# height_m:\n" + h, R"(rec.csv:1:12: expected a height_m between 0.5 and 2.5 (metres), got "")"},
    {"fs_zero", "# fs_hz: 0\n" + h, R"(rec.csv:1:10: expected a positive number for fs_hz, got "0")"},
    {"fs_infinite", "# fs_hz: inf\n" + h, R"(rec.csv:1:10: expected a positive number for fs_hz, got "inf")"},
    {"comment_without_key", "# just a note\n" + h, R"(rec.csv:1:1: expected "# key: value", got "# just a note")"},
    {"comment_with_empty_key", "# : value\n" + h, R"(rec.csv:1:1: expected "# key: value", got "# : value")"},
    {"key_given_twice", "# subject: A\n# subject: B\n" + h,
     R"(rec.csv:2:3: expected each key once, got "subject" again (first on line 1))"},
    // the header row
    {"header_row_misspelt", "t_s,l_toe,l_met1,l_met_5,l_mid,l_heel,r_toe,r_met1,r_met5,r_mid,r_heel\n",
     R"(rec.csv:1:18: expected "l_met5" as header field 4, got "l_met_5")"},
    {"header_row_too_short", "t_s,l_toe\n", R"(rec.csv:1:10: expected "l_met1" as header field 3, got end of line)"},
    {"header_row_with_spaces", "t_s, l_toe,l_met1,l_met5,l_mid,l_heel,r_toe,r_met1,r_met5,r_mid,r_heel\n",
     R"(rec.csv:1:5: expected "l_toe" as header field 2, got " l_toe")"},
    {"header_row_not_ending_in_state", "t_s,l_toe,l_met1,l_met5,l_mid,l_heel,r_toe,r_met1,r_met5,r_mid,r_heel,label\n",
     R"(rec.csv:1:71: expected "state" or end of line as header field 12, got "label")"},
    {"header_row_with_a_column_after_state",
     "t_s,l_toe,l_met1,l_met5,l_mid,l_heel,r_toe,r_met1,r_met5,r_mid,r_heel,state,note\n",
     R"(rec.csv:1:76: expected end of line after "state", got ",note")"},
    // sample rows
    {"force_not_a_number", h + "0,1,2,abc,4,5,6,7,8,9,10,0\n",
     R"(rec.csv:2:7: expected a number for l_met5, got "abc")"},
    {"force_with_trailing_text", h + "0,1.5x,2,3,4,5,6,7,8,9,10,0\n",
     R"(rec.csv:2:3: expected a number for l_toe, got "1.5x")"},
    {"force_with_leading_space", h + "0, 1,2,3,4,5,6,7,8,9,10,0\n",
     R"(rec.csv:2:3: expected a number for l_toe, got " 1")"},
    {"force_with_plus_sign", h + "0,+1,2,3,4,5,6,7,8,9,10,0\n",
     R"(rec.csv:2:3: expected a number for l_toe, got "+1")"},
    {"force_with_decimal_comma", h + "0,1;5,2,3,4,5,6,7,8,9,10,0\n",
     R"(rec.csv:2:3: expected a number for l_toe, got "1;5")"},
    {"force_empty", h + "0,,2,3,4,5,6,7,8,9,10,0\n", R"(rec.csv:2:3: expected a number for l_toe, got "")"},
    {"force_negative", h + "0,1,2,3,4,5,6,7,8,9,-0.5,0\n",
     R"(rec.csv:2:21: expected a force >= 0 for r_heel, got "-0.5")"},
    {"force_nan", h + "0,nan,2,3,4,5,6,7,8,9,10,0\n", R"(rec.csv:2:3: expected a finite number for l_toe, got "nan")"},
    {"force_out_of_range", h + "0,1,2,3,1e999,5,6,7,8,9,10,0\n",
     R"(rec.csv:2:9: expected a number in the range of a double for l_mid, got "1e999")"},
    {"carriage_return_inside_a_row", h + "0,1\r,2,3,4,5,6,7,8,9,10,0\n",
     R"(rec.csv:2:3: expected a number for l_toe, got "1\x0d")"},
    {"long_garbage_is_cut_in_the_message", h + "0," + std::string(50, 'x') + ",2,3,4,5,6,7,8,9,10,0\n",
     "rec.csv:2:3: expected a number for l_toe, got \"" + std::string(40, 'x') + "...\""},
    {"t_s_infinite", h + "inf,1,2,3,4,5,6,7,8,9,10,0\n", R"(rec.csv:2:1: expected a finite number for t_s, got "inf")"},
    {"t_s_negative", h + "-0.01,1,2,3,4,5,6,7,8,9,10,0\n", R"(rec.csv:2:1: expected t_s >= 0, got "-0.01")"},
    {"t_s_repeated", h + "0.01,1,2,3,4,5,6,7,8,9,10,0\n0.01,1,2,3,4,5,6,7,8,9,10,0\n",
     R"(rec.csv:3:1: expected t_s > 0.01 (the row before), got "0.01")"},
    {"t_s_going_back", h + "0.02,1,2,3,4,5,6,7,8,9,10,0\n0.010,1,2,3,4,5,6,7,8,9,10,0\n",
     R"(rec.csv:3:1: expected t_s > 0.02 (the row before), got "0.010")"},
    {"fs_hz_200_with_rows_of_10_ms",
     "# fs_hz: 200\n" + h +
         "0,1,2,3,4,5,6,7,8,9,10,0\n0.01,1,2,3,4,5,6,7,8,9,10,0\n0.02,1,2,3,4,5,6,7,8,9,10,0\n0.03,1,2,3,4,5,6,7,8,9,"
         "10,0\n0.04,1,2,3,4,5,6,7,8,9,10,0\n0.05,1,2,3,4,5,6,7,8,9,10,0\n",
     "rec.csv:8:1: expected rows 1/fs_hz = 0.005 s apart (fs_hz 200), got no step shorter than 0.01 s in the first 5: "
     "does fs_hz match the rows?"},
    {"fs_hz_100_with_rows_of_20_ms",
     h + "0,1,2,3,4,5,6,7,8,9,10,0\n0.02,1,2,3,4,5,6,7,8,9,10,0\n0.04,1,2,3,4,5,6,7,8,9,10,0\n0.06,1,2,3,4,5,6,7,8,9,"
         "10,0\n0.08,1,2,3,4,5,6,7,8,9,10,0\n0.1,1,2,3,4,5,6,7,8,9,10,0\n0.12,1,2,3,4,5,6,7,8,9,10,0\n0.14,1,2,3,4,5,6,"
         "7,8,9,10,0\n0.16,1,2,3,4,5,6,7,8,9,10,0\n0.18,1,2,3,4,5,6,7,8,9,10,0\n0.2,1,2,3,4,5,6,7,8,9,10,0\n0.22,1,2,3,"
         "4,5,6,7,8,9,10,0\n0.24,1,2,3,4,5,6,7,8,9,10,0\n0.26,1,2,3,4,5,6,7,8,9,10,0\n0.28,1,2,3,4,5,6,7,8,9,10,0\n0.3,"
         "1,2,3,4,5,6,7,8,9,10,0\n0.32,1,2,3,4,5,6,7,8,9,10,0\n0.34,1,2,3,4,5,6,7,8,9,10,0\n0.36,1,2,3,4,5,6,7,8,9,10,"
         "0\n0.38,1,2,3,4,5,6,7,8,9,10,0\n0.4,1,2,3,4,5,6,7,8,9,10,0\n",
     "rec.csv:22:1: expected rows 1/fs_hz = 0.01 s apart (fs_hz 100), got no step shorter than 0.02 s in the first 20: "
     "does fs_hz match the rows?"},
    {"rows_faster_than_fs_hz", "# fs_hz: 50\n" + h + row0 + "0.01,1,2,3,4,5,6,7,8,9,10,0\n",
     R"(rec.csv:4:1: expected t_s >= 0.02 (the row before + 1/fs_hz, fs_hz 50; does fs_hz match the rows?), got "0.01")"},
    {"force_beyond_what_the_insole_reports", h + "0,1,2,3,1e308,5,6,7,8,9,10,0\n",
     R"(rec.csv:2:9: expected a force of at most 102350 N (what the insole can report, PROTOCOL.md section 4) for l_mid, got "1e308")"},
    {"state_3", h + "0,1,2,3,4,5,6,7,8,9,10,3\n", R"(rec.csv:2:24: expected state 0, 1, 2 or empty, got "3")"},
    {"state_as_a_word", h + "0,1,2,3,4,5,6,7,8,9,10,walking\n",
     R"(rec.csv:2:24: expected state 0, 1, 2 or empty, got "walking")"},
    {"state_with_leading_zero", h + "0,1,2,3,4,5,6,7,8,9,10,01\n",
     R"(rec.csv:2:24: expected state 0, 1, 2 or empty, got "01")"},
    {"state_with_a_space", h + "0,1,2,3,4,5,6,7,8,9,10, \n",
     R"(rec.csv:2:24: expected state 0, 1, 2 or empty, got " ")"},
    {"too_few_fields", h + "0,1,2,3\n", "rec.csv:2:8: expected 12 fields, got 4"},
    {"state_field_missing", h + "0,1,2,3,4,5,6,7,8,9,10\n", "rec.csv:2:23: expected 12 fields, got 11"},
    {"too_many_fields", h + "0,1,2,3,4,5,6,7,8,9,10,0,5,6\n", "rec.csv:2:25: expected 12 fields, got 14"},
    {"state_without_a_state_column", header_row_without_state + "0,1,2,3,4,5,6,7,8,9,10,0\n",
     "rec.csv:2:23: expected 11 fields, got 12"},
    {"too_few_fields_without_a_state_column", header_row_without_state + "0,1,2\n",
     "rec.csv:2:6: expected 11 fields, got 3"},
    {"comment_after_the_header_row", h + row0 + "# subject: S\n",
     R"(rec.csv:3:1: expected a sample row, got a "#" line (comments come before the header row))"},
    {"blank_line_between_rows", h + row0 + "\n0.01,1,2,3,4,5,6,7,8,9,10,0\n",
     "rec.csv:3:1: expected a sample row, got an empty line"},
    {"blank_lines_then_garbage_at_the_end", h + row0 + "\n\r\n\x1a",
     "rec.csv:3:1: expected a sample row, got an empty line"},
    {"line_longer_than_a_mebibyte", "# note: " + std::string(1 << 20, 'x') + "\n" + h,
     "rec.csv:1:1: expected a line of at most 1048576 bytes, got a longer one"},
};

class recording_reader_rejects : public testing::TestWithParam<malformed_case> {};

TEST_P(recording_reader_rejects, with_the_exact_error) {
  std::istringstream in(GetParam().text);
  try {
    read_recording(in, "rec.csv");
    FAIL() << "no error";
  } catch (const recording_format_error& e) {
    EXPECT_EQ(e.what(), GetParam().error);
  }
}

INSTANTIATE_TEST_SUITE_P(malformed, recording_reader_rejects, testing::ValuesIn(cases),
                         [](const auto& p) { return std::string(p.param.legend); });

}  // namespace
