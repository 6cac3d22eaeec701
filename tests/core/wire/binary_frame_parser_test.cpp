// Table-driven tests of the binary frame parser (gpsd tests/test_packet.c style): each case is a
// byte stream with the frames and counters it must give, fed whole, one byte at a time and in
// random chunks.
#include "core/wire/binary_frame_parser.hpp"

#include <vector>

#include <gtest/gtest.h>

#include "core/wire/crc16.hpp"
#include "tests/core/wire/frame_test_support.hpp"

using namespace insoled::core;
using namespace insoled::core::test;

namespace {

const raw_frame f0 = make_frame(512, 123446);
const raw_frame f1 = make_frame(513, 123456);
const raw_frame f2 = make_frame(514, 123466, 300, 3);

bytes with_byte(bytes b, std::size_t at, std::uint8_t v) {
  b.at(at) = v;
  return b;
}

bytes first(const bytes& b, std::size_t n) { return {b.begin(), b.begin() + n}; }

// A frame whose seq 0x5AA5 puts a false sync pair A5 5A at offsets 4 and 5, followed by a
// version byte of 1 (t_ms 0x101), so the false candidate gets as far as the CRC check.
const raw_frame false_sync = make_frame(0x5AA5, 0x101);
const raw_frame after_false_sync = make_frame(0x5AA6, 0x10B);

raw_frame with_adc(raw_frame f, std::size_t i, std::uint16_t v) {
  f.adc[i] = v;
  return f;
}

bytes with_version(const raw_frame& f, std::uint8_t version) {
  // A frame of another version with a CRC that matches, so only the version is wrong.
  auto b = encode_binary_frame(f);
  b[2] = version;
  const auto crc = crc16_ccitt_false(std::span(b).subspan(2, 28));
  b[30] = static_cast<std::uint8_t>(crc);
  b[31] = static_cast<std::uint8_t>(crc >> 8);
  return {b.begin(), b.end()};
}

const std::vector<parser_case> cases = {
    {"empty input", {}, {}, {}},
    {"the protocol example", binary(f1), {f1}, {.frames = 1}},
    {"back-to-back frames", cat({binary(f0), binary(f1), binary(f2)}), {f0, f1, f2}, {.frames = 3}},
    {"resyncs after leading garbage",
     cat({{0x00, 0x13, 0xA5, 0x00, 0x5A, 0x5A}, binary(f1)}),
     {f1},
     {.frames = 1, .bytes_skipped = 6}},
    {"an A5 before the sync pair is skipped", cat({{0xA5}, binary(f1)}), {f1}, {.frames = 1, .bytes_skipped = 1}},
    {"a corrupted crc drops that frame and counts the lost sample",
     cat({binary(f0), with_byte(binary(f1), 31, 0x00), binary(f2)}),
     {f0, with_lost(f2, 1)},
     {.frames = 2, .crc_errors = 1, .bytes_skipped = 32, .lost_samples = 1}},
    {"a corrupted payload byte fails the crc",
     cat({binary(f0), with_byte(binary(f1), 12, 0x65), binary(f2)}),
     {f0, with_lost(f2, 1)},
     {.frames = 2, .crc_errors = 1, .bytes_skipped = 32, .lost_samples = 1}},
    {"a false sync inside a good frame is not looked at",
     cat({binary(false_sync), binary(after_false_sync)}),
     {false_sync, after_false_sync},
     {.frames = 2}},
    {"a false sync inside a truncated frame does not cost the next good frame",
     cat({first(binary(false_sync), 20), binary(f1)}),
     {f1},
     {.frames = 1, .crc_errors = 2, .bytes_skipped = 20}},
    {"a false sync inside a corrupted frame does not cost the next good frame",
     cat({with_byte(binary(false_sync), 20, 0xFF), binary(f1)}),
     {f1},
     {.frames = 1, .crc_errors = 2, .bytes_skipped = 32}},
    {"a truncated frame followed by a good one",
     cat({first(binary(f0), 17), binary(f1)}),
     {f1},
     {.frames = 1, .crc_errors = 1, .bytes_skipped = 17}},
    {"a frame cut to its sync pair followed by a good one",
     cat({first(binary(f0), 2), binary(f1)}),
     {f1},
     {.frames = 1, .bad_version = 1, .bytes_skipped = 2}},
    {"a wrong version is dropped even with a good crc",
     cat({with_version(f0, 2), binary(f1)}),
     {f1},
     {.frames = 1, .bad_version = 1, .bytes_skipped = 32}},
    {"an adc count above 4095 is out of range",
     cat({binary(with_adc(f0, 9, 4096)), binary(f1)}),
     {f1},
     {.frames = 1, .out_of_range = 1, .bytes_skipped = 32}},
    {"an adc count of 4095 is in range", binary(with_adc(f1, 0, 4095)), {with_adc(f1, 0, 4095)}, {.frames = 1}},
    {"seq wraps 65535 to 0 without loss",
     cat({binary(make_frame(65535, 50)), binary(make_frame(0, 60)), binary(make_frame(2, 80))}),
     {make_frame(65535, 50), make_frame(0, 60), make_frame(2, 80, 100, 1, 1)},
     {.frames = 3, .lost_samples = 1}},
    {"t_ms wraps without loss",
     cat({binary(make_frame(7, 0xFFFFFFFBu)), binary(make_frame(8, 5))}),
     {make_frame(7, 0xFFFFFFFBu), make_frame(8, 5)},
     {.frames = 2}},
    {"a device restart is not a loss",
     cat({binary(make_frame(900, 9000)), binary(make_frame(0, 3))}),
     {make_frame(900, 9000), make_frame(0, 3)},
     {.frames = 2}},
    {"a partial frame at the end waits", cat({binary(f0), first(binary(f1), 10)}), {f0}, {.frames = 1}, 10},
    {"a trailing A5 waits", cat({binary(f0), {0x11, 0xA5}}), {f0}, {.frames = 1, .bytes_skipped = 1}, 1},
    {"a run of A5 keeps only the last", bytes(100, 0xA5), {}, {.bytes_skipped = 99}, 1},
    {"a sync pair followed by too few bytes waits", {0xA5, 0x5A, 0x01}, {}, {}, 3},
    {"reserved flag bits are passed through",
     binary(make_frame(1, 10, 100, 0xF0)),
     {make_frame(1, 10, 100, 0xF0)},
     {.frames = 1}},
};

}  // namespace

TEST(binary_frame_parser, gives_the_frames_and_counters_of_each_table_case) {
  expect_cases<binary_frame_parser>(cases, 40);
}

TEST(binary_frame_parser, accounts_for_every_byte_of_each_table_case) {
  for (const auto& c : cases) {
    const auto r = feed_whole<binary_frame_parser>(c.in);
    EXPECT_EQ(r.counters.frames * 32 + r.counters.bytes_skipped + r.pending, c.in.size()) << c.legend;
    EXPECT_LE(r.pending, binary_frame_parser::max_pending_bytes) << c.legend;
  }
}

TEST(binary_frame_parser, reset_drops_the_partial_frame_and_the_seq_history) {
  binary_frame_parser p;
  std::vector<raw_frame> out;
  const auto a = binary(make_frame(10, 100));
  const auto b = binary(make_frame(20, 200));
  p.feed(a, out);
  p.feed(std::span(b).first(12), out);
  p.reset();
  EXPECT_EQ(p.pending_bytes(), 0u);
  p.feed(b, out);
  EXPECT_EQ(out, (std::vector{make_frame(10, 100), make_frame(20, 200)}));
  EXPECT_EQ(p.counters(), (frame_counters{.frames = 2, .bytes_skipped = 12}));
}

TEST(binary_frame_parser, appends_to_the_output_without_clearing_it) {
  binary_frame_parser p;
  std::vector<raw_frame> out{make_frame(1, 1)};
  p.feed(binary(f1), out);
  EXPECT_EQ(out, (std::vector{make_frame(1, 1), f1}));
}

TEST(binary_frame_parser, grows_the_output_once_per_feed_not_per_frame) {
  bytes in;
  for (std::uint16_t i = 0; i < 100; ++i) {
    const auto b = binary(make_frame(i, 10u * i));
    in.insert(in.end(), b.begin(), b.end());
  }
  binary_frame_parser p;
  std::vector<raw_frame> out;
  p.feed(in, out);
  EXPECT_EQ(out.size(), 100u);
  EXPECT_EQ(out.capacity(), 100u);  // one exact reservation; growth by push_back would overshoot
}
