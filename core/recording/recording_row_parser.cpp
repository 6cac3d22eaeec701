#include "core/recording/recording_row_parser.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>

namespace insoled::core {
namespace {

constexpr std::size_t number_fields = 1 + sensor_count;

std::string field_name(std::size_t i) { return std::string(i == 0 ? std::string_view("t_s") : sensor_names[i - 1]); }

std::uint64_t column_of(std::string_view line, const char* p) {
  return static_cast<std::uint64_t>(p - line.data()) + 1;
}

std::string fields_expected(bool has_state) {
  return "expected " + std::to_string(number_fields + (has_state ? 1 : 0)) + " fields, got ";
}

// Cold path: why the number field i starting at `p` was refused.
line_problem number_problem(std::string_view line, const char* p, std::size_t i) {
  const char* end = line.data() + line.size();
  const std::string_view text(p, static_cast<std::size_t>(std::find(p, end, ',') - p));
  const auto got = ", got " + detail::quoted(text);
  double v = 0;
  const auto [q, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  std::string message;
  if (ec == std::errc::result_out_of_range && q == text.data() + text.size())
    message = "expected a number in the range of a double for " + field_name(i) + got;
  else if (ec != std::errc{} || q != text.data() + text.size())
    message = "expected a number for " + field_name(i) + got;
  else if (!std::isfinite(v))
    message = "expected a finite number for " + field_name(i) + got;
  else if (i == 0)
    message = "expected t_s >= 0" + got;
  else if (v > max_force_n)
    message = "expected a force of at most 102350 N (what the insole can report, PROTOCOL.md section 4) for " +
              field_name(i) + got;
  else
    message = "expected a force >= 0 for " + field_name(i) + got;
  return line_problem{column_of(line, p), std::move(message)};
}

line_problem too_many_fields(std::string_view line, const char* comma, bool has_state) {
  const auto more = std::count(comma, line.data() + line.size(), ',');
  return line_problem{column_of(line, comma),
                      fields_expected(has_state) + std::to_string(number_fields + (has_state ? 1 : 0) + more)};
}

}  // namespace

std::optional<line_problem> parse_sample_row(std::string_view line, bool has_state, recorded_sample& out) {
  const char* p = line.data();
  const char* const end = p + line.size();
  for (std::size_t i = 0; i < number_fields; ++i) {
    double v = 0;
    const auto [q, ec] = std::from_chars(p, end, v);
    if (ec != std::errc{} || (q != end && *q != ',') || !std::isfinite(v) || v < 0 || (i > 0 && v > max_force_n))
      return number_problem(line, p, i);
    if (i == 0)
      out.t_s = v;
    else
      out.force_n[i - 1] = v;
    const bool last = i + 1 == number_fields && !has_state;
    if (q == end) {
      if (last) break;
      return line_problem{line.size() + 1, fields_expected(has_state) + std::to_string(i + 1)};
    }
    if (last) return too_many_fields(line, q, has_state);
    p = q + 1;
  }
  out.reference.reset();
  if (!has_state) return std::nullopt;

  const char* comma = std::find(p, end, ',');
  const std::string_view text(p, static_cast<std::size_t>(comma - p));
  if (text.size() == 1 && text[0] >= '0' && text[0] <= '2')
    out.reference = static_cast<state>(text[0] - '0');
  else if (!text.empty())
    return line_problem{column_of(line, p), "expected state 0, 1, 2 or empty, got " + detail::quoted(text)};
  if (comma != end) return too_many_fields(line, comma, has_state);
  return std::nullopt;
}

}  // namespace insoled::core
