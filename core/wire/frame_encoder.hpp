#pragma once
// Samples to wire bytes (PROTOCOL.md sections 2 and 3), for the simulator, replay tools and tests.

#include <array>
#include <cstdint>
#include <string>

#include "core/wire/binary_frame.hpp"
#include "core/wire/raw_frame.hpp"

namespace insoled::core {

// The 32-byte version-1 frame of `f`, CRC included. lost_before is not sent. Counts are written as
// given, even above 4095 (so tests can build out-of-range frames).
std::array<std::uint8_t, binary_frame_size> encode_binary_frame(const raw_frame& f);

// The text line `seq,t_ms,adc0,...,adc9\n` of `f` (flags and lost_before are not sent).
std::string encode_text_line(const raw_frame& f);

}  // namespace insoled::core
