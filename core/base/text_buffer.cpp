#include "core/base/text_buffer.hpp"

#include <charconv>
#include <cstring>
#include <system_error>

namespace insoled::core {

namespace {
constexpr std::size_t max_number_chars = 32;  // "-2.2250738585072014e-308" and any long long
}  // namespace

std::string shortest_decimal(double v) {
  char text[max_number_chars];
  return std::string(text, std::to_chars(text, text + sizeof text, v).ptr);
}

std::string rounded_decimal(double v, int decimals) {
  char text[max_number_chars];
  const auto r = std::to_chars(text, text + sizeof text, v, std::chars_format::fixed, decimals);
  if (r.ec != std::errc{}) return shortest_decimal(v);  // too long for fixed (|v| beyond 1e20 or so)
  std::string s(text, r.ptr);
  if (s.find('.') != std::string::npos) {  // "3.10" -> "3.1", "30.00" -> "30"
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

text_buffer::text_buffer(std::ostream& out, std::size_t capacity_bytes)
    : out_(out), buf_(capacity_bytes < 64 ? 64 : capacity_bytes) {}

text_buffer::~text_buffer() {
  try {
    flush();
  } catch (...) {  // a stream with exceptions enabled must not take the destructor with it
  }
}

void text_buffer::put(std::string_view text) {
  if (buf_.size() - used_ < text.size()) drain();
  if (text.size() > buf_.size()) {
    out_.write(text.data(), static_cast<std::streamsize>(text.size()));
    return;
  }
  std::memcpy(buf_.data() + used_, text.data(), text.size());
  used_ += text.size();
}

void text_buffer::put_number(double v) {
  if (buf_.size() - used_ < max_number_chars) drain();
  char* p = buf_.data() + used_;
  used_ = static_cast<std::size_t>(std::to_chars(p, p + max_number_chars, v).ptr - buf_.data());
}

void text_buffer::put_number(long long v) {
  if (buf_.size() - used_ < max_number_chars) drain();
  char* p = buf_.data() + used_;
  used_ = static_cast<std::size_t>(std::to_chars(p, p + max_number_chars, v).ptr - buf_.data());
}

void text_buffer::drain() {
  if (used_ == 0) return;
  out_.write(buf_.data(), static_cast<std::streamsize>(used_));
  used_ = 0;
}

void text_buffer::flush() {
  drain();
  out_.flush();
}

}  // namespace insoled::core
