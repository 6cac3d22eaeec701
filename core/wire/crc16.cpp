#include "core/wire/crc16.hpp"

#include <array>
#include <cstddef>

namespace insoled::core {

namespace {

constexpr std::uint16_t poly = 0x1021;
constexpr std::size_t slices = 8;

using crc_table = std::array<std::array<std::uint16_t, 256>, slices>;

// Slicing-by-8: table[k][x] is the CRC (zero init) of byte x followed by k zero bytes, so eight
// message bytes fold into the register with eight independent look-ups.
constexpr crc_table make_table() {
  crc_table t{};
  for (unsigned x = 0; x < 256; ++x) {
    auto c = static_cast<std::uint16_t>(x << 8);
    for (int bit = 0; bit < 8; ++bit) c = static_cast<std::uint16_t>((c & 0x8000) ? (c << 1) ^ poly : c << 1);
    t[0][x] = c;
  }
  for (std::size_t k = 1; k < slices; ++k)
    for (unsigned x = 0; x < 256; ++x) {
      const std::uint16_t prev = t[k - 1][x];
      t[k][x] = static_cast<std::uint16_t>((prev << 8) ^ t[0][prev >> 8]);
    }
  return t;
}

constexpr crc_table table = make_table();

}  // namespace

std::uint16_t crc16_ccitt_false(std::span<const std::uint8_t> bytes) {
  std::uint16_t crc = 0xFFFF;
  const std::uint8_t* p = bytes.data();
  std::size_t n = bytes.size();
  for (; n >= slices; n -= slices, p += slices) {
    crc =
        static_cast<std::uint16_t>(table[7][p[0] ^ (crc >> 8)] ^ table[6][p[1] ^ (crc & 0xFF)] ^ table[5][p[2]] ^
                                   table[4][p[3]] ^ table[3][p[4]] ^ table[2][p[5]] ^ table[1][p[6]] ^ table[0][p[7]]);
  }
  for (; n > 0; --n, ++p) crc = static_cast<std::uint16_t>((crc << 8) ^ table[0][(crc >> 8) ^ *p]);
  return crc;
}

}  // namespace insoled::core
