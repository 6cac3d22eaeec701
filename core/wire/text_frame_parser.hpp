#pragma once
// Bytes in, text-format samples (PROTOCOL.md section 3) and counters out. No I/O.
//
// Resync policy. A line is everything up to and including `\n`; one `\r` just before the `\n` is
// part of the terminator. Each line is checked by parse_text_line(): a good line is delivered, a
// malformed one (including an empty line and a line of more than 256 content bytes) counts in
// bad_lines, a well-formed one with a value too big in out_of_range; the bytes of every line that
// is not delivered, terminator included, count in bytes_skipped. A line is never buffered beyond
// 257 bytes: as soon as it is known to be too long it is counted as one bad line and its bytes are
// skipped up to and including the next `\n`. So the first (partial) line after a connect is
// dropped as a bad line, and a stream without any `\n` costs bounded memory. Every byte fed ends up
// in a good line or in bytes_skipped, except the bytes of the last, unterminated line (at most
// 257) until finish(). Decisions depend only on the byte sequence, never on how it was split between feed() calls.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "core/wire/raw_frame.hpp"
#include "core/wire/seq_tracker.hpp"
#include "core/wire/text_line.hpp"

namespace insoled::core {

class text_frame_parser {
 public:
  static constexpr std::size_t max_pending_bytes = max_text_line_bytes + 1;  // content + `\r`

  // Appends every good sample completed by `bytes` to `out` (flags 0, lost_before set from the seq
  // gap). Never throws on bad data; `bytes` need not outlive the call. Allocates at most once per
  // call (to grow `out`), never per line.
  void feed(std::span<const std::uint8_t> bytes, std::vector<raw_frame>& out);

  const frame_counters& counters() const { return counters_; }

  // The stream has ended (end of a file): the unterminated last line, if any, is taken as a line
  // (delivered, or counted in bad_lines and bytes_skipped), so that no byte goes uncounted.
  void finish(std::vector<raw_frame>& out);

  // Bytes of the unterminated last line held for the next feed() (<= max_pending_bytes).
  std::size_t pending_bytes() const { return line_size_; }

  // For a reconnect: drops the partial line (its bytes counted in bytes_skipped, not as a bad line)
  // and the seq history, so the next sample has lost_before 0. Counters are kept.
  void reset();

 private:
  // One whole line, without its `\n`.
  void on_line(std::string_view line, std::vector<raw_frame>& out);
  // Adds bytes of a line whose `\n` has not come yet; starts discarding if it grows too long.
  void hold(std::string_view part);

  std::array<char, max_pending_bytes> line_{};
  std::size_t line_size_ = 0;
  bool discarding_ = false;  // inside a too-long line, already counted: skip up to its `\n`
  seq_tracker seq_;
  frame_counters counters_;
};

}  // namespace insoled::core
