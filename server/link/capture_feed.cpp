#include "server/link/capture_feed.hpp"

#include <cerrno>

#include "core/wire/binary_frame.hpp"
#include "core/wire/text_line.hpp"
#include "server/base/host_clock.hpp"

namespace insoled::server {

capture_feed::capture_feed(std::string path, config::frame_format format, std::optional<double> start_t_s)
    : path_(std::move(path)), format_(format), configured_start_t_s_(start_t_s) {}

boost::system::error_code capture_feed::open() {
  finished_.reset();
  in_ = std::ifstream(path_, std::ios::binary);
  if (!in_) return {errno ? errno : ENOENT, boost::system::system_category()};
  timeline_start_s_ = configured_start_t_s_ ? *configured_start_t_s_ : host_now_s();
  return {};
}

bool capture_feed::next(std::vector<std::uint8_t>& out) {
  const std::size_t limit =
      format_ == config::frame_format::binary ? core::binary_frame_size : core::max_text_line_bytes + 2;
  const std::size_t before = out.size();
  for (std::size_t i = 0; i < limit; ++i) {
    const int c = in_.get();
    if (c == std::char_traits<char>::eof()) break;
    out.push_back(static_cast<std::uint8_t>(c));
    if (format_ == config::frame_format::text && c == '\n') break;
  }
  if (out.size() > before) return true;
  finished_ = "end of the capture";
  return false;
}

std::string capture_feed::description() const { return "replay of capture " + path_; }

}  // namespace insoled::server
