#include "core/wire/crc16.hpp"

#include <random>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

using insoled::core::crc16_ccitt_false;

namespace {

// The definition, one bit at a time: the reference the table-driven version must match.
std::uint16_t crc16_bitwise(std::span<const std::uint8_t> bytes) {
  std::uint16_t crc = 0xFFFF;
  for (const auto b : bytes) {
    crc = static_cast<std::uint16_t>(crc ^ (b << 8));
    for (int i = 0; i < 8; ++i) crc = static_cast<std::uint16_t>((crc & 0x8000) ? (crc << 1) ^ 0x1021 : crc << 1);
  }
  return crc;
}

std::span<const std::uint8_t> as_bytes(std::string_view s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

}  // namespace

TEST(crc16, matches_the_protocol_test_vector) { EXPECT_EQ(crc16_ccitt_false(as_bytes("123456789")), 0x29B1); }

TEST(crc16, of_nothing_is_the_initial_value) { EXPECT_EQ(crc16_ccitt_false({}), 0xFFFF); }

TEST(crc16, matches_the_bitwise_definition_at_every_length_and_offset) {
  std::mt19937 rng(7);
  std::vector<std::uint8_t> data(200);
  for (auto& b : data) b = static_cast<std::uint8_t>(rng());
  for (std::size_t off = 0; off < 8; ++off)
    for (std::size_t n = 0; n + off <= data.size(); ++n) {
      const auto s = std::span(data).subspan(off, n);
      ASSERT_EQ(crc16_ccitt_false(s), crc16_bitwise(s)) << "offset " << off << " length " << n;
    }
}
