#pragma once
// The layout of the 32-byte binary frame, version 1 (PROTOCOL.md section 2), and the check of one
// candidate. Shared by binary_frame_parser and the encoder.

#include <cstddef>
#include <cstdint>
#include <span>

#include "core/wire/raw_frame.hpp"

namespace insoled::core {

inline constexpr std::size_t binary_frame_size = 32;
inline constexpr std::uint8_t sync_0 = 0xA5;
inline constexpr std::uint8_t sync_1 = 0x5A;
inline constexpr std::uint8_t binary_frame_version = 1;
inline constexpr std::size_t crc_begin = 2;  // the CRC covers bytes [crc_begin, crc_offset)
inline constexpr std::size_t crc_offset = 30;

enum class frame_check { good, bad_version, bad_crc, out_of_range };

// Checks the candidate that starts with the sync pair at bytes[0], in this order: version, CRC,
// ADC range. On `good` fills `out` (lost_before untouched); otherwise leaves `out` unspecified.
// Reserved flag bits are passed through, not checked (PROTOCOL gives no reason to drop them).
frame_check decode_binary_frame(std::span<const std::uint8_t, binary_frame_size> bytes, raw_frame& out);

}  // namespace insoled::core
