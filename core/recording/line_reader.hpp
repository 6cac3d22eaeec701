#pragma once
// Splits a stream into lines, reading it in large blocks so that no line is copied or allocated.

#include <cstddef>
#include <cstdint>
#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/recording/recording_error.hpp"

namespace insoled::core {

class line_reader {
 public:
  static constexpr std::size_t default_max_line_bytes = std::size_t{1} << 20;

  // `in` must outlive the reader. Lines longer than max_line_bytes (without their line end) are
  // an error. The reader reads blocks of up to 64 KiB and holds at most max_line_bytes + 2 bytes
  // of memory however long the stream is.
  explicit line_reader(std::istream& in, std::size_t max_line_bytes = default_max_line_bytes);

  // The next line without its "\n" or "\r\n", valid until the next call. A last line without a
  // final newline is still a line; nothing after the last "\n" is no line. Returns nullopt at the
  // end of the stream or on a problem (then problem() is set and every later call returns nullopt).
  std::optional<std::string_view> next();

  // 1-based number of the line last returned (0 before the first); on a problem, of the line
  // where it happened.
  std::uint64_t line() const { return line_; }
  const std::optional<line_problem>& problem() const { return problem_; }

 private:
  bool refill();  // false when nothing more can be read
  bool grow();    // false when the buffer is already as large as a line may be
  std::nullopt_t fail(std::string message);
  std::string too_long() const;

  std::istream& in_;
  std::size_t max_line_bytes_;
  std::vector<char> buf_;
  std::size_t begin_ = 0;  // first unread byte in buf_
  std::size_t end_ = 0;    // one past the last byte read into buf_
  bool eof_ = false;
  std::uint64_t line_ = 0;
  std::optional<line_problem> problem_;
};

}  // namespace insoled::core
