#pragma once
// Builds a recording_header from the lines before the samples (PROTOCOL.md section 5): the
// "# key: value" comment lines, then the header row. Text in, header or problem out; no I/O.

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "core/recording/recording.hpp"
#include "core/recording/recording_error.hpp"

namespace insoled::core {

class recording_header_parser {
 public:
  // REQUIRES: `line` starts with '#' and has no line end. `line_no` (1-based) is remembered to
  // name the first place of a key given twice. Known keys are checked; others go to extra.
  std::optional<line_problem> comment_line(std::string_view line, std::uint64_t line_no);

  // "t_s,l_toe,...,r_heel" exactly, optionally followed by ",state" (sets has_state_column).
  std::optional<line_problem> header_row(std::string_view line);

  const recording_header& header() const { return header_; }

 private:
  std::optional<line_problem> known_key(std::string_view key, std::string_view value, std::uint64_t value_column);

  recording_header header_;
  std::map<std::string, std::uint64_t, std::less<>> key_lines_;  // key -> line it was given on
};

}  // namespace insoled::core
