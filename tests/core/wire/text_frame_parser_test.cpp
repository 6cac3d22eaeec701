// Table-driven tests of the text line parser: each case is a byte stream with the samples and
// counters it must give, fed whole, one byte at a time and in random chunks.
#include "core/wire/text_frame_parser.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/core/wire/frame_test_support.hpp"

using namespace insoled::core;
using namespace insoled::core::test;

namespace {

raw_frame sample(std::uint16_t seq, std::uint32_t t_ms, std::uint32_t lost_before = 0) {
  return make_frame(seq, t_ms, 100, 0, lost_before);
}

std::string line(std::uint16_t seq, std::uint32_t t_ms) { return encode_text_line(sample(seq, t_ms)); }

const std::string adcs = "100,200,300,400,500,600,700,800,900,1000";
const std::string good = line(513, 123456);                                      // 52 bytes with its `\n`
const std::string padded_256 = std::string(256 - 51, '0') + good.substr(0, 51);  // leading zeros

const std::vector<parser_case> cases = {
    {"empty input", {}, {}, {}},
    {"one line ended by \\n", text(good), {sample(513, 123456)}, {.frames = 1}},
    {"one line ended by \\r\\n", text("513,123456," + adcs + "\r\n"), {sample(513, 123456)}, {.frames = 1}},
    {"a gap in seq counts lost samples",
     text(line(10, 100) + line(13, 130)),
     {sample(10, 100), sample(13, 130, 2)},
     {.frames = 2, .lost_samples = 2}},
    {"seq wraps 65535 to 0 without loss",
     text(line(65535, 10) + line(0, 20)),
     {sample(65535, 10), sample(0, 20)},
     {.frames = 2}},
    {"t_ms wraps without loss",
     text(line(1, 4294967290u) + line(2, 4)),
     {sample(1, 4294967290u), sample(2, 4)},
     {.frames = 2}},
    {"resyncs after a leading partial line",
     text("00,400,500\n" + good),
     {sample(513, 123456)},
     {.frames = 1, .bad_lines = 1, .bytes_skipped = 11}},
    {"an empty line is a bad line",
     text("\n" + good),
     {sample(513, 123456)},
     {.frames = 1, .bad_lines = 1, .bytes_skipped = 1}},
    {"a lone \\r\\n is a bad line", text("\r\n"), {}, {.bad_lines = 1, .bytes_skipped = 2}},
    {"eleven fields are a bad line", text("1,2,3,4,5,6,7,8,9,10,11\n"), {}, {.bad_lines = 1, .bytes_skipped = 24}},
    {"thirteen fields are a bad line",
     text("1,2,3,4,5,6,7,8,9,10,11,12,13\n"),
     {},
     {.bad_lines = 1, .bytes_skipped = 30}},
    {"a trailing comma is a bad line",
     text("1,2,3,4,5,6,7,8,9,10,11,12,\n"),
     {},
     {.bad_lines = 1, .bytes_skipped = 28}},
    {"an empty field is a bad line", text("1,2,,4,5,6,7,8,9,10,11,12\n"), {}, {.bad_lines = 1, .bytes_skipped = 26}},
    {"a space is a bad line", text("1, 2,3,4,5,6,7,8,9,10,11,12\n"), {}, {.bad_lines = 1, .bytes_skipped = 28}},
    {"a sign is a bad line", text("+1,2,3,4,5,6,7,8,9,10,11,12\n"), {}, {.bad_lines = 1, .bytes_skipped = 28}},
    {"a \\r inside the line is a bad line",
     text("1,2\r,3,4,5,6,7,8,9,10,11,12\n"),
     {},
     {.bad_lines = 1, .bytes_skipped = 28}},
    {"\\r\\r\\n is a bad line", text("513,123456," + adcs + "\r\r\n"), {}, {.bad_lines = 1, .bytes_skipped = 54}},
    {"binary garbage is a bad line", {0xA5, 0x5A, 0x00, 0xFF, '\n'}, {}, {.bad_lines = 1, .bytes_skipped = 5}},
    {"an adc count above 4095 is out of range",
     text("1,2,3,4,5,6,7,8,9,10,11,4096\n"),
     {},
     {.out_of_range = 1, .bytes_skipped = 29}},
    {"a seq above 65535 is out of range", text("65536,2," + adcs + "\n"), {}, {.out_of_range = 1, .bytes_skipped = 49}},
    {"a t_ms above 2^32-1 is out of range",
     text("1,4294967296," + adcs + "\n"),
     {},
     {.out_of_range = 1, .bytes_skipped = 54}},
    {"a huge number is out of range, not a crash",
     text("1,2," + std::string(60, '9') + ",4,5,6,7,8,9,10,11,12\n"),
     {},
     {.out_of_range = 1, .bytes_skipped = 86}},
    {"the largest values are in range",
     text("65535,4294967295,4095,4095,4095,4095,4095,4095,4095,4095,4095,4095\n"),
     {[] {
       raw_frame f = make_frame(65535, 4294967295u, 0, 0);
       f.adc.fill(4095);
       return f;
     }()},
     {.frames = 1}},
    {"leading zeros are allowed", text("0513,000123456," + adcs + "\n"), {sample(513, 123456)}, {.frames = 1}},
    {"a line of 256 bytes is good", text(padded_256 + "\n"), {sample(513, 123456)}, {.frames = 1}},
    {"a line of 256 bytes and \\r\\n is good", text(padded_256 + "\r\n"), {sample(513, 123456)}, {.frames = 1}},
    {"a line of 257 bytes is a bad line",
     text("0" + padded_256 + "\n" + good),
     {sample(513, 123456)},
     {.frames = 1, .bad_lines = 1, .bytes_skipped = 258}},
    {"a very long line is one bad line and costs nothing after it",
     text(std::string(10000, '1') + "\n" + good),
     {sample(513, 123456)},
     {.frames = 1, .bad_lines = 1, .bytes_skipped = 10001}},
    {"a very long unterminated line is counted at once",
     text(std::string(1000, 'x')),
     {},
     {.bad_lines = 1, .bytes_skipped = 1000}},
    {"an unterminated last line waits", text(good + "1,2,3"), {sample(513, 123456)}, {.frames = 1}, 5},
    {"a trailing \\r of a full-length line waits", text(padded_256 + "\r"), {}, {}, 257},
};

}  // namespace

TEST(text_frame_parser, gives_the_samples_and_counters_of_each_table_case) {
  expect_cases<text_frame_parser>(cases, 80);
}

TEST(text_frame_parser, never_holds_more_than_one_line) {
  text_frame_parser p;
  std::vector<raw_frame> out;
  const std::uint8_t x = '7';
  for (int i = 0; i < 100000; ++i) {
    p.feed(std::span(&x, 1), out);
    ASSERT_LE(p.pending_bytes(), text_frame_parser::max_pending_bytes);
  }
  EXPECT_EQ(p.counters(), (frame_counters{.bad_lines = 1, .bytes_skipped = 100000}));
}

TEST(text_frame_parser, reset_drops_the_partial_line_and_the_seq_history) {
  text_frame_parser p;
  std::vector<raw_frame> out;
  p.feed(text(line(10, 100) + "20,200,1"), out);
  p.reset();
  EXPECT_EQ(p.pending_bytes(), 0u);
  p.feed(text(line(30, 300)), out);
  EXPECT_EQ(out, (std::vector{sample(10, 100), sample(30, 300)}));
  EXPECT_EQ(p.counters(), (frame_counters{.frames = 2, .bytes_skipped = 8}));
}

TEST(text_frame_parser, reset_ends_the_discarding_of_a_long_line) {
  text_frame_parser p;
  std::vector<raw_frame> out;
  p.feed(text(std::string(300, '5')), out);
  p.reset();
  p.feed(text(line(30, 300)), out);
  EXPECT_EQ(out, (std::vector{sample(30, 300)}));
  EXPECT_EQ(p.counters(), (frame_counters{.frames = 1, .bad_lines = 1, .bytes_skipped = 300}));
}

TEST(text_frame_parser, grows_the_output_once_per_feed_not_per_line) {
  std::string in;
  for (std::uint16_t i = 0; i < 100; ++i) in += "0,0,0,0,0,0,0,0,0,0,0,0\n";
  text_frame_parser p;
  std::vector<raw_frame> out;
  p.feed(text(in), out);
  EXPECT_EQ(out.size(), 100u);
  EXPECT_EQ(out.capacity(), 100u);  // one exact reservation; growth by push_back would overshoot
}
