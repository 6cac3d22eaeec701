#include "server/link/capture_feed.hpp"

#include <cerrno>

#include "core/wire/binary_frame.hpp"
#include "core/wire/text_line.hpp"

namespace insoled::server {

capture_feed::capture_feed(std::string path, config::frame_format format)
    : path_(std::move(path)), format_(format) {}

boost::system::error_code capture_feed::open() {
  in_ = std::ifstream(path_, std::ios::binary);
  if (!in_) return {errno ? errno : ENOENT, boost::system::system_category()};
  return {};
}

bool capture_feed::next(std::vector<std::uint8_t>& out) {
  const std::size_t limit = format_ == config::frame_format::binary ? core::binary_frame_size
                                                                    : core::max_text_line_bytes + 2;
  const std::size_t before = out.size();
  for (std::size_t i = 0; i < limit; ++i) {
    const int c = in_.get();
    if (c == std::char_traits<char>::eof()) break;
    out.push_back(static_cast<std::uint8_t>(c));
    if (format_ == config::frame_format::text && c == '\n') break;
  }
  return out.size() > before;
}

std::string capture_feed::description() const { return "replay of capture " + path_; }

}  // namespace insoled::server
