// The binary parser's results do not depend on how the stream is split, and its invariants hold
// on random and randomly corrupted streams.
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/wire/binary_frame_parser.hpp"
#include "tests/core/wire/frame_test_support.hpp"

using namespace insoled::core;
using namespace insoled::core::test;

namespace {

// Good frames, garbage, a corrupted frame, a false sync and a truncated frame, in one buffer.
bytes mixed_stream() {
  bytes truncated = binary(make_frame(0x5AA5, 0x101));
  truncated.resize(21);
  bytes corrupted = binary(make_frame(4, 40));
  corrupted[15] ^= 0x10;
  return cat({{0x00, 0xA5, 0x5A},
              binary(make_frame(1, 10)),
              binary(make_frame(2, 20)),
              {0xA5},
              binary(make_frame(3, 30)),
              corrupted,
              binary(make_frame(5, 50)),
              truncated,
              binary(make_frame(6, 60)),
              binary(make_frame(0x5AA5, 0x101)),
              binary(make_frame(0x5AA6, 0x10B)),
              {0xA5, 0x5A, 0x01}});
}

raw_frame random_frame(test_rng& rng, std::uint16_t seq, std::uint32_t t_ms) {
  raw_frame f;
  f.flags = static_cast<std::uint8_t>(rng() & 3);
  f.seq = seq;
  f.t_ms = t_ms;
  // Low bytes of 0xA5 and seq/t_ms bytes of A5 5A now and then: false syncs inside payloads.
  for (auto& a : f.adc) a = static_cast<std::uint16_t>(rng() % 4 == 0 ? 0x0A5 : rng() & 0x0FFF);
  return f;
}

// Bytes biased towards the sync pair, so that random input hits many candidates.
bytes random_bytes(test_rng& rng, std::size_t n) {
  bytes b(n);
  for (auto& x : b) {
    const auto r = rng() % 8;
    x = static_cast<std::uint8_t>(r == 0 ? 0xA5 : r == 1 ? 0x5A : r == 2 ? 0x01 : rng());
  }
  return b;
}

}  // namespace

TEST(binary_frame_parser, gives_the_same_result_in_any_split) {
  const bytes in = mixed_stream();
  const auto whole = feed_whole<binary_frame_parser>(in);
  EXPECT_EQ(whole.frames.size(), 7u);
  EXPECT_EQ(whole.counters.crc_errors, 3u);
  EXPECT_EQ(whole.counters.bad_version, 1u);
  EXPECT_EQ(whole.pending, 3u);
  expect_split_independent<binary_frame_parser>(in);
}

TEST(binary_frame_parser, gives_the_same_result_at_every_pair_of_split_points) {
  expect_split_independent_at_every_pair<binary_frame_parser>(mixed_stream());
}

TEST(binary_frame_parser, survives_random_bytes_and_accounts_for_each_one) {
  test_rng rng(2024);
  for (int iter = 0; iter < 3000; ++iter) {
    const bytes in = random_bytes(rng, rng() % 600);
    const auto whole = feed_whole<binary_frame_parser>(in);
    const auto& c = whole.counters;
    ASSERT_EQ(c.frames * 32 + c.bytes_skipped + whole.pending, in.size()) << "iteration " << iter;
    ASSERT_LE(whole.pending, binary_frame_parser::max_pending_bytes);
    ASSERT_EQ(c.frames, whole.frames.size());
    for (const auto& f : whole.frames) {  // anything delivered really is in the input
      const auto b = binary(f);
      ASSERT_NE(std::search(in.begin(), in.end(), b.begin(), b.end()), in.end());
    }
    ASSERT_EQ(feed_random_chunks<binary_frame_parser>(in, rng(), 50), whole) << "iteration " << iter;
  }
}

// Every frame left intact comes out, whatever was done to its neighbours. A corrupted frame joined
// with its neighbour's bytes can still pass the 16-bit CRC by chance (about 1 in 65536 candidates):
// such frames are allowed as extras, but must stay rare.
TEST(binary_frame_parser, delivers_every_untouched_frame_of_a_corrupted_stream) {
  test_rng rng(99);
  std::size_t extras = 0;
  for (int iter = 0; iter < 400; ++iter) {
    bytes in;
    std::vector<raw_frame> intact;  // the frames left alone, lost_before 0
    std::uint16_t seq = static_cast<std::uint16_t>(rng());
    std::uint32_t t_ms = rng();
    for (int k = 0; k < 60; ++k, ++seq, t_ms += 10) {
      const raw_frame f = random_frame(rng, seq, t_ms);
      bytes b = binary(f);
      switch (rng() % 10) {
        case 0:
          b[rng() % 32] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
          break;  // bit flip
        // Truncated, but not to 31 bytes: a frame missing only its last byte whose CRC high byte
        // is A5 is (rightly) accepted with the next frame's sync byte, which then loses that
        // frame; 1 in 256 such cases, too often for this test's exact expectations.
        case 1: b.resize(1 + rng() % 30); break;
        case 2:
          b.insert(b.begin(), {0xA5, 0x5A});
          b.erase(b.begin() + 2 + rng() % 30);
          break;
        case 3: {  // garbage before an intact frame
          const bytes g = random_bytes(rng, rng() % 40);
          in.insert(in.end(), g.begin(), g.end());
          [[fallthrough]];
        }
        default: intact.push_back(f);
      }
      in.insert(in.end(), b.begin(), b.end());
    }
    const auto whole = feed_whole<binary_frame_parser>(in);
    const auto& c = whole.counters;
    ASSERT_EQ(c.frames * 32 + c.bytes_skipped + whole.pending, in.size());
    std::uint64_t lost = 0;
    std::size_t next = 0;  // intact frames found so far, in order
    for (const auto& f : whole.frames) {
      lost += f.lost_before;
      if (next < intact.size() && with_lost(f, 0) == intact[next])
        ++next;
      else
        ++extras;
    }
    ASSERT_EQ(next, intact.size()) << "iteration " << iter << ": an intact frame was lost";
    ASSERT_EQ(lost, c.lost_samples);
    ASSERT_EQ(feed_random_chunks<binary_frame_parser>(in, rng(), 64), whole) << "iteration " << iter;
  }
  EXPECT_LE(extras, 3u);
}
