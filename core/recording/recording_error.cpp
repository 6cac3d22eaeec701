#include "core/recording/recording_error.hpp"

#include <utility>

namespace insoled::core {

std::string recording_error::what() const {
  if (line == 0) return file + ": " + message;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + message;
}

recording_format_error::recording_format_error(recording_error e)
    : std::runtime_error(e.what()), error_(std::move(e)) {}

namespace detail {

std::string quoted(std::string_view text) {
  constexpr std::size_t max_shown = 40;
  constexpr char hex[] = "0123456789abcdef";
  std::string out = "\"";
  for (std::size_t i = 0; i < text.size() && i < max_shown; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 0xf];
    }
  }
  if (text.size() > max_shown) out += "...";
  out += '"';
  return out;
}

}  // namespace detail
}  // namespace insoled::core
