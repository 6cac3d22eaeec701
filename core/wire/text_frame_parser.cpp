#include "core/wire/text_frame_parser.hpp"

#include <algorithm>
#include <cstring>

#include "core/wire/frame_delivery.hpp"

namespace insoled::core {

namespace {

constexpr std::size_t min_good_line_bytes = 2 * (2 + sensor_count);  // "0,0,...,0\n"

std::string_view as_chars(std::span<const std::uint8_t> bytes) {
  return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

}  // namespace

void text_frame_parser::feed(std::span<const std::uint8_t> bytes, std::vector<raw_frame>& out) {
  detail::reserve_frames(out, (line_size_ + bytes.size()) / min_good_line_bytes);
  std::string_view rest = as_chars(bytes);
  while (!rest.empty()) {
    const auto nl = rest.find('\n');
    if (nl == std::string_view::npos) {
      if (discarding_)
        counters_.bytes_skipped += rest.size();
      else
        hold(rest);
      return;
    }
    const std::string_view part = rest.substr(0, nl);
    rest.remove_prefix(nl + 1);
    if (discarding_) {
      counters_.bytes_skipped += part.size() + 1;
      discarding_ = false;
    } else if (line_size_ == 0) {
      on_line(part, out);  // the common case: the whole line is in this feed, no copy
    } else if (line_size_ + part.size() > max_pending_bytes) {
      ++counters_.bad_lines;
      counters_.bytes_skipped += line_size_ + part.size() + 1;
      line_size_ = 0;
    } else {
      std::copy(part.begin(), part.end(), line_.begin() + line_size_);
      const std::string_view line(line_.data(), line_size_ + part.size());
      line_size_ = 0;
      on_line(line, out);
    }
  }
}

void text_frame_parser::on_line(std::string_view line, std::vector<raw_frame>& out) {
  const std::size_t size = line.size() + 1;
  if (line.ends_with('\r')) line.remove_suffix(1);
  raw_frame f;
  switch (parse_text_line(line, f)) {
    case line_check::good: detail::deliver_frame(f, seq_, counters_, out); return;
    case line_check::malformed: ++counters_.bad_lines; break;
    case line_check::out_of_range: ++counters_.out_of_range; break;
  }
  counters_.bytes_skipped += size;
}

void text_frame_parser::hold(std::string_view part) {
  const std::size_t size = line_size_ + part.size();
  // 256 content bytes plus a `\r` that may turn out to be the start of `\r\n` still fit.
  const bool too_long = size > max_pending_bytes || (size == max_pending_bytes && part.back() != '\r');
  if (too_long) {
    ++counters_.bad_lines;
    counters_.bytes_skipped += size;
    line_size_ = 0;
    discarding_ = true;
    return;
  }
  std::copy(part.begin(), part.end(), line_.begin() + line_size_);
  line_size_ = size;
}

void text_frame_parser::finish(std::vector<raw_frame>& out) {
  if (line_size_ == 0) return;
  const std::string_view line(line_.data(), line_size_);
  line_size_ = 0;
  const auto skipped_before = counters_.bytes_skipped;
  on_line(line, out);
  if (counters_.bytes_skipped > skipped_before) --counters_.bytes_skipped;  // it has no `\n` to count
}

void text_frame_parser::reset() {
  counters_.bytes_skipped += line_size_;
  line_size_ = 0;
  discarding_ = false;
  seq_.reset();
}

}  // namespace insoled::core
