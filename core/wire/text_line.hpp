#pragma once
// One line of the text format (PROTOCOL.md section 3): `seq,t_ms,adc0,...,adc9`.

#include <cstddef>
#include <string_view>

#include "core/wire/raw_frame.hpp"

namespace insoled::core {

inline constexpr std::size_t max_text_line_bytes = 256;  // content, without `\n` or `\r\n`

enum class line_check { good, malformed, out_of_range };

// Checks one line's content (terminator already removed). `malformed`: longer than
// max_text_line_bytes, or not exactly 12 comma-separated fields of one or more ASCII digits (no
// signs, spaces or empty fields; leading zeros are allowed). `out_of_range`: well formed, but
// seq > 65535, t_ms > 2^32 - 1 or an ADC count > 4095. On `good` fills `out` (flags 0,
// lost_before untouched); otherwise leaves `out` unspecified.
line_check parse_text_line(std::string_view content, raw_frame& out);

}  // namespace insoled::core
