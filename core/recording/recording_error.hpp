#pragma once
// What is wrong with a recording (PROTOCOL.md section 5), and where.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace insoled::core {

// The first problem found in a recording. Lines and columns are 1-based; a column counts bytes
// from the start of the line (not UTF-8 characters). line == 0 means the problem is not inside the
// text (the file could not be opened).
struct recording_error {
  std::string file;  // the name the reader was given, usually the path
  std::uint64_t line = 0;
  std::uint64_t column = 0;
  std::string message;  // "expected ..., got ..."

  // "FILE:LINE:COLUMN: message", or "FILE: message" when line == 0.
  std::string what() const;
};

// Thrown by read_recording and write_recording; carries the structured error.
class recording_format_error : public std::runtime_error {
 public:
  explicit recording_format_error(recording_error e);
  const recording_error& error() const noexcept { return error_; }

 private:
  recording_error error_;
};

// A problem inside one line, before the reader adds the file name and line number.
struct line_problem {
  std::uint64_t column = 1;
  std::string message;
};

namespace detail {
// `text` in double quotes for a message: `"` and `\` escaped, bytes outside printable ASCII as
// \xNN, cut after 40 bytes with "..." so a garbage line cannot flood a log.
std::string quoted(std::string_view text);
}  // namespace detail

}  // namespace insoled::core
