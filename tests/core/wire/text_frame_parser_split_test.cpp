// The text parser's results do not depend on how the stream is split, and on random and randomly
// corrupted streams it agrees with a plain reference reader written differently (whole buffer,
// split into lines, then into fields).
#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/wire/seq_tracker.hpp"
#include "core/wire/text_frame_parser.hpp"
#include "tests/core/wire/frame_test_support.hpp"

using namespace insoled::core;
using namespace insoled::core::test;

namespace {

std::vector<std::string> split_fields(const std::string& s) {
  std::vector<std::string> fields(1);
  for (const char c : s) {
    if (c == ',')
      fields.emplace_back();
    else
      fields.back() += c;
  }
  return fields;
}

bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// Reads a whole buffer by the rules of PROTOCOL.md section 3, the slow and obvious way.
parse_result reference_read(const std::string& in) {
  parse_result r;
  seq_tracker seq;
  std::size_t at = 0;
  for (auto nl = in.find('\n'); nl != std::string::npos; at = nl + 1, nl = in.find('\n', at)) {
    std::string content = in.substr(at, nl - at);
    const std::size_t size = content.size() + 1;
    if (!content.empty() && content.back() == '\r') content.pop_back();
    const auto fields = split_fields(content);
    if (content.size() > 256 || fields.size() != 12 || !std::all_of(fields.begin(), fields.end(), all_digits)) {
      ++r.counters.bad_lines;
      r.counters.bytes_skipped += size;
      continue;
    }
    std::vector<std::uint64_t> v;
    for (std::string digits : fields) {
      digits.erase(0, std::min(digits.find_first_not_of('0'), digits.size() - 1));
      v.push_back(digits.size() > 12 ? ~std::uint64_t{0} : std::stoull(digits));
    }
    bool ok = v[0] <= 65535 && v[1] <= 4294967295u;
    for (int i = 2; i < 12; ++i) ok = ok && v[i] <= 4095;
    if (!ok) {
      ++r.counters.out_of_range;
      r.counters.bytes_skipped += size;
      continue;
    }
    raw_frame f;
    f.seq = static_cast<std::uint16_t>(v[0]);
    f.t_ms = static_cast<std::uint32_t>(v[1]);
    for (int i = 0; i < 10; ++i) f.adc[i] = static_cast<std::uint16_t>(v[2 + i]);
    f.lost_before = seq.on_frame(f.seq, f.t_ms);
    r.counters.lost_samples += f.lost_before;
    ++r.counters.frames;
    r.frames.push_back(f);
  }
  const std::size_t tail = in.size() - at;  // the unterminated last line
  if (tail > 257 || (tail == 257 && in.back() != '\r')) {
    ++r.counters.bad_lines;
    r.counters.bytes_skipped += tail;
  } else {
    r.pending = tail;
  }
  return r;
}

std::string random_line(test_rng& rng, std::uint16_t seq, std::uint32_t t_ms) {
  raw_frame f;
  f.seq = seq;
  f.t_ms = t_ms;
  for (auto& a : f.adc) a = static_cast<std::uint16_t>(rng() % 4096);
  std::string s = encode_text_line(f);
  if (rng() % 2) s.insert(s.size() - 1, "\r");
  return s;
}

// A few ways a serial line garbles text.
void corrupt(test_rng& rng, std::string& s) {
  using namespace std::string_literals;
  static const std::string alphabet = "0123456789,,,\r\n\n x-9\0"s;  // NUL included
  if (s.empty()) return;
  const std::size_t at = rng() % s.size();
  switch (rng() % 5) {
    case 0: s[at] = alphabet[rng() % alphabet.size()]; break;
    case 1: s.erase(at, 1 + rng() % 8); break;
    case 2: s.insert(at, std::string(1 + rng() % 4, alphabet[rng() % alphabet.size()])); break;
    case 3: s.insert(at, std::string(200 + rng() % 200, '1')); break;  // a runaway line
    default: s[at] = static_cast<char>(rng()); break;
  }
}

const std::string mixed_stream =
    "9,0,1\n"
    "1,10,1,2,3,4,5,6,7,8,9,10\n"
    "2,20,1,2,3,4,5,6,7,8,9,10\r\n"
    "\n"
    "3,30,1,2,3,4,5,6,7,8,9,4096\n"
    "4,40,1,2,3,4,5,6,7,8,9,10\n" +
    std::string(300, '7') +
    "\n"
    "6,60,1,2,3,4,5,6,7,8,9,10\r\n"
    "7,70,1,2";

}  // namespace

TEST(text_frame_parser, gives_the_same_result_in_any_split) {
  const bytes in = text(mixed_stream);
  const auto whole = feed_whole<text_frame_parser>(in);
  EXPECT_EQ(whole, reference_read(mixed_stream));
  EXPECT_EQ(whole.frames.size(), 4u);
  expect_split_independent<text_frame_parser>(in);
}

TEST(text_frame_parser, gives_the_same_result_at_every_pair_of_split_points) {
  expect_split_independent_at_every_pair<text_frame_parser>(
      text(mixed_stream.substr(0, 140) + mixed_stream.substr(mixed_stream.size() - 60)));
}

TEST(text_frame_parser, agrees_with_the_reference_on_corrupted_streams) {
  test_rng rng(31);
  for (int iter = 0; iter < 500; ++iter) {
    std::string s;
    std::uint16_t seq = static_cast<std::uint16_t>(rng());
    std::uint32_t t_ms = rng();
    for (int k = 0; k < 30; ++k, ++seq, t_ms += 10) s += random_line(rng, seq, t_ms);
    for (int k = rng() % 12; k > 0; --k) corrupt(rng, s);
    const bytes in = text(s);
    const auto whole = feed_whole<text_frame_parser>(in);
    ASSERT_EQ(whole, reference_read(s)) << "iteration " << iter << ":\n" << s;
    ASSERT_EQ(feed_random_chunks<text_frame_parser>(in, rng(), 120), whole) << "iteration " << iter;
  }
}

TEST(text_frame_parser, agrees_with_the_reference_on_random_bytes) {
  test_rng rng(5);
  static const std::string alphabet = "0123456789,\n\r";
  for (int iter = 0; iter < 2000; ++iter) {
    std::string s(rng() % 400, '\0');
    for (auto& c : s) c = rng() % 10 == 0 ? static_cast<char>(rng()) : alphabet[rng() % alphabet.size()];
    const auto whole = feed_whole<text_frame_parser>(text(s));
    ASSERT_EQ(whole, reference_read(s)) << "iteration " << iter;
    ASSERT_EQ(feed_random_chunks<text_frame_parser>(text(s), rng(), 30), whole);
  }
}
