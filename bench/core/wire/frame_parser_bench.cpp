// Throughput of the frame parsers (BENCHMARKS.md): clean binary input, binary input with 1 % of
// frames corrupted, and clean text lines. A stream of 32768 samples is fed in reads of the size
// given as the argument (4 KiB, and 61 bytes so that most reads end inside a frame), as a serial
// reader would; frames go into a reused vector.
#include <random>
#include <span>
#include <vector>

#include <benchmark/benchmark.h>

#include "core/wire/binary_frame_parser.hpp"
#include "core/wire/crc16.hpp"
#include "core/wire/frame_encoder.hpp"
#include "core/wire/text_frame_parser.hpp"

namespace {

using namespace insoled::core;

constexpr std::size_t frame_count = 32768;  // 1 MiB of binary frames

raw_frame sample(std::mt19937& rng, std::size_t i) {
  raw_frame f;
  f.flags = flag_left_link_up;
  f.seq = static_cast<std::uint16_t>(i);
  f.t_ms = static_cast<std::uint32_t>(10 * i);
  for (auto& a : f.adc) a = static_cast<std::uint16_t>(rng() % 4096);
  return f;
}

// One frame in `corrupt_every` gets a payload byte changed (0: none).
std::vector<std::uint8_t> binary_stream(std::size_t corrupt_every) {
  std::mt19937 rng(1);
  std::vector<std::uint8_t> s;
  for (std::size_t i = 0; i < frame_count; ++i) {
    auto b = encode_binary_frame(sample(rng, i));
    if (corrupt_every != 0 && i % corrupt_every == corrupt_every / 2) b[12 + rng() % 16] ^= 0x5A;
    s.insert(s.end(), b.begin(), b.end());
  }
  return s;
}

std::vector<std::uint8_t> text_stream() {
  std::mt19937 rng(1);
  std::vector<std::uint8_t> s;
  for (std::size_t i = 0; i < frame_count; ++i) {
    const auto line = encode_text_line(sample(rng, i));
    s.insert(s.end(), line.begin(), line.end());
  }
  return s;
}

template <class Parser>
void run(benchmark::State& st, const std::vector<std::uint8_t>& in) {
  Parser parser;
  std::vector<raw_frame> out;
  out.reserve(frame_count);
  const auto read_size = static_cast<std::size_t>(st.range(0));
  for (auto _ : st) {
    out.clear();
    for (std::size_t at = 0; at < in.size(); at += read_size)
      parser.feed(std::span(in).subspan(at, std::min(read_size, in.size() - at)), out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations() * in.size()));
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations() * out.size()));  // good frames
}

void bm_binary_parser_clean(benchmark::State& st) { run<binary_frame_parser>(st, binary_stream(0)); }
BENCHMARK(bm_binary_parser_clean)->Arg(4096)->Arg(61);

void bm_binary_parser_1pct_corrupted(benchmark::State& st) { run<binary_frame_parser>(st, binary_stream(100)); }
BENCHMARK(bm_binary_parser_1pct_corrupted)->Arg(4096)->Arg(61);

void bm_text_parser_clean(benchmark::State& st) { run<text_frame_parser>(st, text_stream()); }
BENCHMARK(bm_text_parser_clean)->Arg(4096)->Arg(61);

void bm_crc16_frame_body(benchmark::State& st) {
  std::vector<std::uint8_t> body(28, 0x5A);
  for (auto _ : st) {
    body[0] = static_cast<std::uint8_t>(body[0] + 1);
    benchmark::DoNotOptimize(crc16_ccitt_false(body));
  }
  st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations() * body.size()));
}
BENCHMARK(bm_crc16_frame_body);

}  // namespace
