#pragma once
// CRC-16/CCITT-FALSE, the checksum of the binary frame (PROTOCOL.md section 2).

#include <cstdint>
#include <span>

namespace insoled::core {

// CRC-16/CCITT-FALSE of `bytes`: poly 0x1021, init 0xFFFF, no reflection, no final xor.
// crc16_ccitt_false("123456789") == 0x29B1. Pure; any length, including zero (gives 0xFFFF).
std::uint16_t crc16_ccitt_false(std::span<const std::uint8_t> bytes);

}  // namespace insoled::core
