#pragma once
// Samples lost to gaps in `seq` (PROTOCOL.md section 2), shared by the binary and text parsers.
//
// Given the (seq, t_ms) of each good frame in arrival order, on_frame() returns how many samples
// were lost just before it. The rules, in the order they are applied:
//
//  1. The first frame after construction or reset(): 0 lost (nothing to compare with).
//  2. Device clock went backwards, i.e. t_ms - last t_ms (mod 2^32) >= 2^31: the device restarted.
//     0 lost; the frame becomes the new baseline. (A genuine t_ms wrap at 2^32 ms is forwards and
//     is handled by the modular difference; so is any forward step below 2^31 ms, ~24.8 days.)
//  3. Duplicate: seq equal to the last seq: 0 lost; the baseline moves to this frame's t_ms.
//  4. Otherwise lost = (seq - last seq - 1) mod 65536, plus 65536 for every whole seq cycle the
//     device clock says also passed: the clock counts elapsed / nominal_period_ms samples, and the
//     whole number of extra 65536-sample cycles nearest to that estimate is added (never
//     subtracted). This only matters for a gap of more than 655 s at 100 Hz without a reset().
//
// A restart whose new clock happens to be ahead of the old one (device was up only briefly, link
// down for longer) cannot be told from a gap and is counted as loss. A reader calls reset() when it
// reconnects, so that the first frame of the new connection is not compared with the old one.
// Not thread-safe; pure (no clocks: time comes only from the frames).

#include <cstdint>

namespace insoled::core {

inline constexpr std::uint32_t nominal_period_ms = 10;  // 100 Hz, PROTOCOL.md section 1

class seq_tracker {
 public:
  // Lost samples just before the frame (seq, t_ms), by the rules above; updates the baseline.
  std::uint32_t on_frame(std::uint16_t seq, std::uint32_t t_ms);

  // Forget the baseline: the next frame counts as the first.
  void reset() { has_last_ = false; }

 private:
  bool has_last_ = false;
  std::uint16_t last_seq_ = 0;
  std::uint32_t last_t_ms_ = 0;
};

}  // namespace insoled::core
