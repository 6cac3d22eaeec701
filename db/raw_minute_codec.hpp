#pragma once
// The compact encoding of raw samples kept in raw_minutes.data (schema.hpp, version 3): one row
// holds the samples of (part of) one UTC minute, each sample's host time and its ten 12-bit ADC
// counts, as the insole sent them (PROTOCOL.md sections 2 and 3; forces are the calibration's).
//
// Byte layout, format 1. Integers little-endian; offsets in bytes:
//
//   0   u8       format = 1
//   1   f64      t0_s: host time of the first sample, IEEE-754 binary64, s since the Unix epoch
//   9   u32      n: samples in the row, >= 1
//   13  u32      period_us: nominal sample period, microseconds (10000 at 100 Hz)
//   17  u32      k: time corrections
//   21  10 x u16 the first sample's ADC counts, sensor order (core/insole/sensor_layout.hpp)
//   41  k x {u32 index, i32 correction_us}: indices strictly increasing, in 1..n-1
//   41+8k        blocks of the samples 1..n-1, 16 samples each (the last one may be shorter, m):
//                5 bytes: the bit width w (0..13) of each sensor's values, 4 bits each, sensor
//                2j in the low nibble of byte j, sensor 2j+1 in the high nibble; then for each
//                sensor in order its m values, w bits each, least significant bit first, padded
//                with zero bits to a whole byte. A value is zigzag(adc[i] - adc[i-1]) for that
//                sensor (zigzag: 0, -1, 1, -2, ... -> 0, 1, 2, 3, ...).
//
// Times: the offset of sample i from t0_s, in microseconds, is offset[0] = 0 and
// offset[i] = offset[i-1] + period_us + correction_us (0 unless i has a correction). The encoder
// adds a correction wherever the decoded time would be more than max_time_error_us off, so a gap
// (lost samples, a link down) is one correction and clock drift one every few hundred samples;
// every decoded t_s is within max_time_error_us (plus rounding to 1 us) of the pushed one.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/insole/calibration.hpp"

namespace insoled::db {

inline constexpr std::uint8_t raw_format = 1;
inline constexpr std::int64_t max_time_error_us = 500;
inline constexpr std::size_t raw_block_samples = 16;

struct raw_sample {
  double t_s = 0;         // host time, s since the Unix epoch
  core::adc_array adc{};  // 0..4095, sensor order

  bool operator==(const raw_sample&) const = default;
};

// Encodes one row incrementally: the work per sample is a few operations, a block is packed
// every 16 samples, finish() assembles the row. Not thread-safe.
class raw_minute_encoder {
 public:
  explicit raw_minute_encoder(std::uint32_t period_us = 10000) : period_us_(period_us) {}

  // REQUIRES: t_s later than the previous sample's by less than 2000 s (a row spans a minute);
  // counts <= 4095 (larger ones are stored as 4095).
  void push(double t_s, const core::adc_array& adc);
  std::uint32_t samples() const { return n_; }
  double first_t_s() const { return t0_s_; }
  // The row's bytes (empty when nothing was pushed); the encoder starts afresh.
  std::vector<std::byte> finish();

 private:
  void pack_block();

  std::uint32_t period_us_;
  std::uint32_t n_ = 0;
  double t0_s_ = 0;
  std::int64_t decoded_us_ = 0;  // offset of the last sample as the decoder will see it
  core::adc_array first_{}, last_{};
  std::vector<std::byte> corrections_, blocks_;
  std::array<std::array<std::uint16_t, raw_block_samples>, core::sensor_count> pending_{};
  std::size_t pending_n_ = 0;
};

// The samples of a row, or nullopt when `data` is not a well-formed format-1 row (wrong format,
// truncated, trailing bytes, indices out of order, counts outside 0..4095).
std::optional<std::vector<raw_sample>> decode_raw_minute(std::span<const std::byte> data);

}  // namespace insoled::db
