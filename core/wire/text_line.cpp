#include "core/wire/text_line.hpp"

#include <array>
#include <cstdint>

namespace insoled::core {

namespace {

constexpr std::size_t field_count = 2 + sensor_count;
constexpr std::uint64_t saturated = std::uint64_t{1} << 33;  // above every limit; stops overflow

}  // namespace

line_check parse_text_line(std::string_view content, raw_frame& out) {
  if (content.size() > max_text_line_bytes) return line_check::malformed;
  std::array<std::uint64_t, field_count> v{};
  std::size_t field = 0;
  std::size_t digits = 0;
  std::uint64_t cur = 0;
  for (const char c : content) {
    if (c >= '0' && c <= '9') {
      cur = cur >= saturated ? cur : cur * 10 + static_cast<unsigned>(c - '0');
      ++digits;
    } else if (c == ',' && digits > 0 && field + 1 < field_count) {
      v[field++] = cur;
      cur = 0;
      digits = 0;
    } else {
      return line_check::malformed;
    }
  }
  if (digits == 0 || field + 1 != field_count) return line_check::malformed;
  v[field] = cur;

  bool in_range = v[0] <= 0xFFFF && v[1] <= 0xFFFFFFFF;
  for (std::size_t i = 0; i < sensor_count; ++i) in_range = in_range && v[2 + i] <= adc_max;
  if (!in_range) return line_check::out_of_range;
  out.flags = 0;
  out.seq = static_cast<std::uint16_t>(v[0]);
  out.t_ms = static_cast<std::uint32_t>(v[1]);
  for (std::size_t i = 0; i < sensor_count; ++i) out.adc[i] = static_cast<std::uint16_t>(v[2 + i]);
  return line_check::good;
}

}  // namespace insoled::core
