// libFuzzer target `frames` (tests/fuzz/README.md): a byte stream read by the binary or the text
// frame parser (PROTOCOL.md sections 2 and 3), once whole and once cut into pieces, against each
// other: the parsers promise that their decisions depend only on the byte sequence, never on how
// it was split between feed() calls.
//
// Input: byte 0 bit 0 chooses the parser (0 binary, 1 text); byte 1 (mod 16) is the number c of
// cut bytes that follow, each (mod 48) + 1 the size of the next piece, used round robin; the rest
// is the stream. Checked: the same frames and counters both ways, frames == counters.frames,
// every ADC count <= 4095, bounded pending bytes, and for the binary format every byte accounted
// (32 per good frame plus bytes_skipped, once finished).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/wire/binary_frame.hpp"
#include "core/wire/binary_frame_parser.hpp"
#include "core/wire/text_frame_parser.hpp"
#include "tests/fuzz/fuzz_require.hpp"

using namespace insoled;
using fuzz::require;

namespace {

template <class Parser>
void whole_against_pieces(std::span<const std::uint8_t> stream, std::span<const std::uint8_t> cuts, bool binary) {
  Parser whole;
  std::vector<core::raw_frame> a;
  whole.feed(stream, a);
  require(whole.pending_bytes() <= Parser::max_pending_bytes, "pending bytes bounded");
  whole.finish(a);

  Parser pieces;
  std::vector<core::raw_frame> b;
  std::size_t at = 0, k = 0;
  while (at < stream.size()) {
    const std::size_t piece = cuts.empty() ? 1 : cuts[k++ % cuts.size()] % 48 + 1;
    const std::size_t n = std::min(piece, stream.size() - at);
    pieces.feed(stream.subspan(at, n), b);
    require(pieces.pending_bytes() <= Parser::max_pending_bytes, "pending bytes bounded");
    at += n;
  }
  pieces.finish(b);

  require(a == b, "the same frames whole and in pieces");
  require(whole.counters() == pieces.counters(), "the same counters whole and in pieces");
  require(whole.counters().frames == a.size(), "counters.frames counts the frames delivered");
  for (const auto& f : a)
    for (const auto count : f.adc) require(count <= 4095, "ADC counts within 12 bits");
  if (binary)
    require(whole.counters().frames * core::binary_frame_size + whole.counters().bytes_skipped == stream.size(),
            "every byte in a good frame or skipped");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const bool binary = (data[0] & 1) == 0;
  const std::size_t c = std::min<std::size_t>(data[1] % 16, size - 2);
  const std::span<const std::uint8_t> cuts(data + 2, c);
  const std::span<const std::uint8_t> stream(data + 2 + c, size - 2 - c);
  if (binary)
    whole_against_pieces<core::binary_frame_parser>(stream, cuts, true);
  else
    whole_against_pieces<core::text_frame_parser>(stream, cuts, false);
  return 0;
}
