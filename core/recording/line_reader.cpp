#include "core/recording/line_reader.hpp"

#include <algorithm>
#include <cstring>
#include <string>
#include <utility>

namespace insoled::core {

namespace {
constexpr std::size_t block_bytes = std::size_t{1} << 16;
}

line_reader::line_reader(std::istream& in, std::size_t max_line_bytes)
    : in_(in), max_line_bytes_(max_line_bytes), buf_(std::min(block_bytes, max_line_bytes + 2)) {}

std::optional<std::string_view> line_reader::next() {
  if (problem_) return std::nullopt;
  for (;;) {
    const char* first = buf_.data() + begin_;
    const auto* nl = static_cast<const char*>(std::memchr(first, '\n', end_ - begin_));
    std::size_t len = 0;
    if (nl != nullptr) {
      len = static_cast<std::size_t>(nl - first);
      begin_ += len + 1;
    } else if (!refill()) {
      if (problem_) return std::nullopt;
      if (begin_ == end_) return std::nullopt;
      first = buf_.data() + begin_;  // refill() may have moved the bytes
      len = end_ - begin_;           // a last line without a final newline
      begin_ = end_;
    } else {
      continue;
    }
    ++line_;
    if (len > 0 && first[len - 1] == '\r') --len;
    if (len > max_line_bytes_) return fail(too_long());
    return std::string_view(first, len);
  }
}

bool line_reader::refill() {
  if (eof_) return false;
  if (begin_ > 0) {
    std::memmove(buf_.data(), buf_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  if (end_ == buf_.size() && !grow()) {  // a full buffer and no newline: the line is too long
    ++line_;
    fail(too_long());
    return false;
  }
  in_.read(buf_.data() + end_, static_cast<std::streamsize>(buf_.size() - end_));
  const auto got = static_cast<std::size_t>(in_.gcount());
  end_ += got;
  if (in_.bad()) {
    ++line_;
    fail("expected more input, got a read error");
    return false;
  }
  eof_ = got == 0;
  return !eof_;
}

bool line_reader::grow() {
  const auto largest = max_line_bytes_ + 2;  // room for the line, "\r" and "\n"
  if (buf_.size() >= largest) return false;
  buf_.resize(std::min(largest, 2 * buf_.size()));
  return true;
}

std::nullopt_t line_reader::fail(std::string message) {
  problem_ = line_problem{1, std::move(message)};
  return std::nullopt;
}

std::string line_reader::too_long() const {
  return "expected a line of at most " + std::to_string(max_line_bytes_) + " bytes, got a longer one";
}

}  // namespace insoled::core
