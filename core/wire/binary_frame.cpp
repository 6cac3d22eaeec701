#include "core/wire/binary_frame.hpp"

#include "core/wire/crc16.hpp"

namespace insoled::core {

namespace {

std::uint16_t load_u16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }

std::uint32_t load_u32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

}  // namespace

frame_check decode_binary_frame(std::span<const std::uint8_t, binary_frame_size> bytes, raw_frame& out) {
  const std::uint8_t* p = bytes.data();
  if (p[2] != binary_frame_version) return frame_check::bad_version;
  const auto body = bytes.subspan(crc_begin, crc_offset - crc_begin);
  if (crc16_ccitt_false(body) != load_u16(p + crc_offset)) return frame_check::bad_crc;
  unsigned high = 0;  // any bit above 4095 in any count
  for (std::size_t i = 0; i < sensor_count; ++i) {
    out.adc[i] = load_u16(p + 10 + 2 * i);
    high |= out.adc[i];
  }
  if (high > adc_max) return frame_check::out_of_range;
  out.flags = p[3];
  out.seq = load_u16(p + 4);
  out.t_ms = load_u32(p + 6);
  return frame_check::good;
}

}  // namespace insoled::core
