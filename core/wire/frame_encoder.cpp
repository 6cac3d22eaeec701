#include "core/wire/frame_encoder.hpp"

#include <charconv>
#include <span>

#include "core/wire/crc16.hpp"

namespace insoled::core {

namespace {

void store_u16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}

void store_u32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

// Appends `v` in decimal. (One bounded buffer per number: with a shared one for the whole line,
// GCC's -O3 -Wstringop-overflow cannot see that to_chars never fails there.)
void append_decimal(std::string& out, std::uint32_t v) {
  char digits[10];  // a uint32 has at most 10 decimal digits
  out.append(digits, std::to_chars(digits, digits + sizeof digits, v).ptr);
}

}  // namespace

std::array<std::uint8_t, binary_frame_size> encode_binary_frame(const raw_frame& f) {
  std::array<std::uint8_t, binary_frame_size> b{};
  b[0] = sync_0;
  b[1] = sync_1;
  b[2] = binary_frame_version;
  b[3] = f.flags;
  store_u16(&b[4], f.seq);
  store_u32(&b[6], f.t_ms);
  for (std::size_t i = 0; i < sensor_count; ++i) store_u16(&b[10 + 2 * i], f.adc[i]);
  const auto body = std::span(b).subspan(crc_begin, crc_offset - crc_begin);
  store_u16(&b[crc_offset], crc16_ccitt_false(body));
  return b;
}

std::string encode_text_line(const raw_frame& f) {
  std::string line;
  line.reserve(64);  // 5 + 10 + 10 * 4 digits, 11 commas, `\n`
  append_decimal(line, f.seq);
  line += ',';
  append_decimal(line, f.t_ms);
  for (const auto a : f.adc) {
    line += ',';
    append_decimal(line, a);
  }
  line += '\n';
  return line;
}

}  // namespace insoled::core
