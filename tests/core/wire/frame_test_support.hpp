#pragma once
// Helpers for the frame parser tests: building streams, feeding them in any split, printing.

#include <algorithm>
#include <cstdint>
#include <ostream>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "core/wire/frame_encoder.hpp"
#include "core/wire/raw_frame.hpp"

namespace insoled::core {

// So that failed expectations show frames and counters, not bytes.
inline void PrintTo(const raw_frame& f, std::ostream* os) {
  *os << "{seq " << f.seq << ", t_ms " << f.t_ms << ", flags " << int{f.flags} << ", adc";
  for (const auto a : f.adc) *os << ' ' << a;
  *os << ", lost_before " << f.lost_before << '}';
}

inline void PrintTo(const frame_counters& c, std::ostream* os) {
  *os << "{frames " << c.frames << ", crc_errors " << c.crc_errors << ", bad_version " << c.bad_version
      << ", out_of_range " << c.out_of_range << ", bad_lines " << c.bad_lines << ", bytes_skipped " << c.bytes_skipped
      << ", lost_samples " << c.lost_samples << '}';
}

}  // namespace insoled::core

namespace insoled::core::test {

using bytes = std::vector<std::uint8_t>;

// 32 seeded random bits a call (std::mt19937 itself returns unsigned long here).
class test_rng {
 public:
  explicit test_rng(std::uint32_t seed) : engine_(seed) {}
  std::uint32_t operator()() { return static_cast<std::uint32_t>(engine_()); }

 private:
  std::mt19937 engine_;
};

// A frame with adc = base, base + 100, ..., base + 900 (the PROTOCOL example for base 100).
inline raw_frame make_frame(std::uint16_t seq, std::uint32_t t_ms, std::uint16_t base = 100,
                            std::uint8_t flags = flag_left_link_up, std::uint32_t lost_before = 0) {
  raw_frame f;
  f.flags = flags;
  f.seq = seq;
  f.t_ms = t_ms;
  for (std::size_t i = 0; i < f.adc.size(); ++i) f.adc[i] = static_cast<std::uint16_t>(base + 100 * i);
  f.lost_before = lost_before;
  return f;
}

// The same frame with lost_before set, as a parser delivers it.
inline raw_frame with_lost(raw_frame f, std::uint32_t lost) {
  f.lost_before = lost;
  return f;
}

inline bytes binary(const raw_frame& f) {
  const auto b = encode_binary_frame(f);
  return {b.begin(), b.end()};
}

inline bytes text(std::string_view s) { return {s.begin(), s.end()}; }

inline bytes cat(std::initializer_list<bytes> parts) {
  bytes out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

struct parse_result {
  std::vector<raw_frame> frames;
  frame_counters counters;
  std::size_t pending = 0;

  bool operator==(const parse_result&) const = default;
};

// Feeds `in` to a fresh Parser in pieces ending at each of the sorted `cuts`, then the rest.
template <class Parser>
parse_result feed_split(const bytes& in, std::span<const std::size_t> cuts) {
  Parser p;
  parse_result r;
  std::size_t at = 0;
  for (const std::size_t c : cuts) {
    p.feed(std::span(in).subspan(at, c - at), r.frames);
    at = c;
  }
  p.feed(std::span(in).subspan(at), r.frames);
  r.counters = p.counters();
  r.pending = p.pending_bytes();
  return r;
}

template <class Parser>
parse_result feed_whole(const bytes& in) {
  return feed_split<Parser>(in, {});
}

template <class Parser>
parse_result feed_bytewise(const bytes& in) {
  std::vector<std::size_t> cuts(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) cuts[i] = i;
  return feed_split<Parser>(in, cuts);
}

// Chunks of 1..max_chunk bytes, chosen by `seed`.
template <class Parser>
parse_result feed_random_chunks(const bytes& in, std::uint32_t seed, std::size_t max_chunk = 97) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> len(1, max_chunk);
  std::vector<std::size_t> cuts;
  for (std::size_t at = len(rng); at < in.size(); at += len(rng)) cuts.push_back(at);
  return feed_split<Parser>(in, cuts);
}

// One row of a parser table (gpsd tests/test_packet.c style): a stream and what it must give.
struct parser_case {
  std::string legend;
  bytes in;
  std::vector<raw_frame> frames;
  frame_counters counters;
  std::size_t pending = 0;
};

// Each case gives its frames, counters and pending bytes fed whole, bytewise and in random chunks.
template <class Parser>
void expect_cases(const std::vector<parser_case>& cases, std::size_t max_chunk) {
  for (const auto& c : cases) {
    const parse_result expected{c.frames, c.counters, c.pending};
    EXPECT_EQ(feed_whole<Parser>(c.in), expected) << c.legend << " (whole)";
    EXPECT_EQ(feed_bytewise<Parser>(c.in), expected) << c.legend << " (bytewise)";
    for (std::uint32_t seed = 1; seed <= 5; ++seed)
      EXPECT_EQ(feed_random_chunks<Parser>(c.in, seed, max_chunk), expected)
          << c.legend << " (chunks, seed " << seed << ")";
  }
}

// Feeding `in` split at any one point, one byte at a time or in 200 seeded random chunkings gives
// what feeding it whole gives.
template <class Parser>
void expect_split_independent(const bytes& in) {
  const auto whole = feed_whole<Parser>(in);
  for (std::size_t i = 0; i <= in.size(); ++i) {
    const std::size_t cut[] = {i};
    ASSERT_EQ(feed_split<Parser>(in, cut), whole) << "split at " << i;
  }
  ASSERT_EQ(feed_bytewise<Parser>(in), whole) << "bytewise";
  for (std::uint32_t seed = 1; seed <= 200; ++seed)
    ASSERT_EQ(feed_random_chunks<Parser>(in, seed, 1 + seed % 90), whole) << "seed " << seed;
}

// The same for every pair of split points (quadratic: keep `in` to a few hundred bytes).
template <class Parser>
void expect_split_independent_at_every_pair(const bytes& in) {
  const auto whole = feed_whole<Parser>(in);
  for (std::size_t i = 0; i <= in.size(); ++i)
    for (std::size_t j = i; j <= in.size(); ++j) {
      const std::size_t cuts[] = {i, j};
      ASSERT_EQ(feed_split<Parser>(in, cuts), whole) << "splits " << i << ", " << j;
    }
}

}  // namespace insoled::core::test
