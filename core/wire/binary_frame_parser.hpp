#pragma once
// Bytes in, binary frames (PROTOCOL.md section 2) and counters out. No I/O.
//
// Resync policy. The parser looks for the sync pair A5 5A. Bytes before a sync pair are skipped.
// At a sync pair it waits for 32 bytes and checks the candidate: version, then CRC, then every ADC
// count <= 4095. A good candidate is delivered and scanning continues right after it. A bad one
// is counted (bad_version, crc_errors or out_of_range), its first byte is skipped, and the search
// for a sync pair resumes one byte after the candidate's sync byte: the rest of the candidate is
// scanned again, so a false A5 5A inside garbage or inside a truncated frame never costs the good
// frame that follows it. Every byte fed ends up either in a good frame or in bytes_skipped, except
// the at most 31 bytes still pending (a sync pair still waiting for its frame, or a trailing A5).
// Decisions depend only on the byte sequence, never on how it was split between feed() calls.
// Lost samples: see core/wire/seq_tracker.hpp.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/wire/binary_frame.hpp"
#include "core/wire/raw_frame.hpp"
#include "core/wire/seq_tracker.hpp"

namespace insoled::core {

class binary_frame_parser {
 public:
  static constexpr std::size_t max_pending_bytes = binary_frame_size - 1;

  // Appends every good frame completed by `bytes` to `out` (lost_before set from the seq gap).
  // Never throws on bad data; `bytes` need not outlive the call. Allocates at most once per call
  // (to grow `out`), never per frame.
  void feed(std::span<const std::uint8_t> bytes, std::vector<raw_frame>& out);

  const frame_counters& counters() const { return counters_; }

  // The stream has ended (end of a file): the bytes still pending (a truncated last frame) count
  // in bytes_skipped. `out` is for symmetry with text_frame_parser::finish; nothing is delivered.
  void finish(std::vector<raw_frame>& out);

  // Bytes held for the next feed() (<= max_pending_bytes).
  std::size_t pending_bytes() const { return pending_size_; }

  // For a reconnect: drops the pending bytes (counted in bytes_skipped) and the seq history, so the
  // next frame has lost_before 0. Counters are kept.
  void reset();

 private:
  // Scans `bytes` from the start; returns how many were decided (the rest, < 32 bytes, must wait).
  std::size_t scan(std::span<const std::uint8_t> bytes, std::vector<raw_frame>& out);

  std::array<std::uint8_t, 2 * binary_frame_size> stage_{};  // pending bytes, then new ones
  std::size_t pending_size_ = 0;
  seq_tracker seq_;
  frame_counters counters_;
};

}  // namespace insoled::core
