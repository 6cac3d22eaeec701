#include "core/recording/recording_header_parser.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <vector>

namespace insoled::core {
namespace {

constexpr std::string_view blanks = " \t";

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(blanks);
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(blanks) - first + 1);
}

bool parse_positive(std::string_view s, double& out) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc{} && end == s.data() + s.size() && std::isfinite(out) && out > 0;
}

constexpr std::size_t header_fields = 1 + sensor_count;  // without the optional state

std::string_view header_field(std::size_t i) { return i == 0 ? "t_s" : sensor_names[i - 1]; }

}  // namespace

std::optional<line_problem> recording_header_parser::comment_line(std::string_view line, std::uint64_t line_no) {
  const auto colon = line.find(':');
  const auto key = trim(line.substr(1, colon == std::string_view::npos ? 0 : colon - 1));
  if (colon == std::string_view::npos || key.empty())
    return line_problem{1, "expected \"# key: value\", got " + detail::quoted(line)};
  const auto key_column = static_cast<std::uint64_t>(key.data() - line.data()) + 1;
  if (const auto it = key_lines_.find(key); it != key_lines_.end())
    return line_problem{key_column, "expected each key once, got " + detail::quoted(key) + " again (first on line " +
                                        std::to_string(it->second) + ")"};
  key_lines_.emplace(std::string(key), line_no);

  const auto rest = line.substr(colon + 1);
  const auto value = trim(rest);
  const auto value_column =
      static_cast<std::uint64_t>((value.empty() ? rest.data() + rest.size() : value.data()) - line.data() + 1);
  return known_key(key, value, value_column);
}

std::optional<line_problem> recording_header_parser::known_key(std::string_view key, std::string_view value,
                                                               std::uint64_t value_column) {
  const auto problem = [&](std::string_view expected) {
    return line_problem{value_column, "expected " + std::string(expected) + ", got " + detail::quoted(value)};
  };
  if (key == "insole-recording") {
    if (value != "1") return problem("insole-recording version 1");
    header_.version = 1;
  } else if (key == "subject") {
    header_.subject = value;
  } else if (key == "group") {
    if (value != "healthy" && value != "patient") return problem("group healthy or patient");
    header_.group = value;
  } else if (key == "height_m") {
    double h = 0;
    if (!parse_positive(value, h) || h < min_height_m || h > max_height_m)
      return problem("a height_m between 0.5 and 2.5 (metres)");
    header_.height_m = h;
  } else if (key == "fs_hz") {
    if (!parse_positive(value, header_.fs_hz)) return problem("a positive number for fs_hz");
  } else if (key == "start") {
    header_.start = value;
  } else {
    header_.extra.emplace(std::string(key), std::string(value));
  }
  return std::nullopt;
}

std::optional<line_problem> recording_header_parser::header_row(std::string_view line) {
  std::vector<std::string_view> fields;
  for (std::size_t pos = 0;;) {
    const auto comma = std::min(line.find(',', pos), line.size());
    fields.push_back(line.substr(pos, comma - pos));
    if (comma == line.size()) break;
    pos = comma + 1;
  }
  const auto column_of = [&](std::string_view f) { return static_cast<std::uint64_t>(f.data() - line.data()) + 1; };
  const auto as_field = [](std::string_view name, std::size_t i) {
    return "expected \"" + std::string(name) + "\" as header field " + std::to_string(i + 1) + ", got ";
  };
  for (std::size_t i = 0; i < header_fields; ++i) {
    if (i == fields.size()) return line_problem{line.size() + 1, as_field(header_field(i), i) + "end of line"};
    if (fields[i] != header_field(i))
      return line_problem{column_of(fields[i]), as_field(header_field(i), i) + detail::quoted(fields[i])};
  }
  header_.has_state_column = fields.size() > header_fields;
  if (header_.has_state_column && fields[header_fields] != "state")
    return line_problem{column_of(fields[header_fields]), "expected \"state\" or end of line as header field 12, got " +
                                                              detail::quoted(fields[header_fields])};
  if (fields.size() > header_fields + 1) {
    const auto extra = line.substr(column_of(fields[header_fields + 1]) - 2);
    return line_problem{column_of(extra), "expected end of line after \"state\", got " + detail::quoted(extra)};
  }
  return std::nullopt;
}

}  // namespace insoled::core
