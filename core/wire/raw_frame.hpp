#pragma once
// One sample as the insole sends it, before calibration (PROTOCOL.md sections 2 and 3).

#include <cstdint>

#include "core/insole/calibration.hpp"

namespace insoled::core {

struct raw_frame {
  std::uint8_t flags = 0;  // bit 0: left insole link up; bit 1: battery low (binary frames only)
  std::uint16_t seq = 0;   // +1 per sample, wraps 65535 -> 0
  std::uint32_t t_ms = 0;  // device clock, ms since power-on, wraps
  adc_array adc{};         // 0..4095, sensor order
  // Samples lost just before this one, from the gap in `seq` (0 for the first frame).
  std::uint32_t lost_before = 0;

  bool operator==(const raw_frame&) const = default;
};

inline constexpr std::uint8_t flag_left_link_up = 0x01;
inline constexpr std::uint8_t flag_battery_low = 0x02;

// What a frame parser has seen so far. Every byte fed is either part of a good frame or counted
// in bytes_skipped.
struct frame_counters {
  std::uint64_t frames = 0;         // good frames delivered
  std::uint64_t crc_errors = 0;     // candidate frames whose CRC did not match
  std::uint64_t bad_version = 0;    // candidate frames with a version other than 1
  std::uint64_t out_of_range = 0;   // frames or lines with an ADC count > 4095 (or a field too big)
  std::uint64_t bad_lines = 0;      // text format only: lines that are not 12 unsigned integers
  std::uint64_t bytes_skipped = 0;  // bytes not part of any good frame
  std::uint64_t lost_samples = 0;   // sum of the gaps in seq (see core/wire/seq_tracker.hpp)

  bool operator==(const frame_counters&) const = default;
};

}  // namespace insoled::core
