#include "server/link/recording_feed.hpp"

#include <cerrno>
#include <cmath>

#include "core/wire/frame_encoder.hpp"
#include "server/base/log.hpp"

namespace insoled::server {

recording_feed::recording_feed(std::string path, config::frame_format format, core::calibration cal)
    : path_(std::move(path)), format_(format), calibration_(std::move(cal)) {}

boost::system::error_code recording_feed::open() {
  reader_.reset();
  in_ = std::ifstream(path_, std::ios::binary);
  if (!in_) return {errno ? errno : ENOENT, boost::system::system_category()};
  reader_ = std::make_unique<core::recording_reader>(in_, path_);
  if (!reader_->read_header()) {
    log(log_level::warning, "replay: ", reader_->error()->what());
    return {EINVAL, boost::system::system_category()};
  }
  seq_ = 0;
  return {};
}

bool recording_feed::next(std::vector<std::uint8_t>& out) {
  core::recorded_sample s;
  if (!reader_ || !reader_->next(s)) {
    if (reader_ && reader_->error()) log(log_level::warning, "replay: ", reader_->error()->what());
    return false;
  }
  core::raw_frame f;
  f.flags = core::flag_left_link_up;
  f.seq = seq_++;
  f.t_ms = static_cast<std::uint32_t>(std::llround(s.t_s * 1000));
  for (std::size_t i = 0; i < core::sensor_count; ++i) f.adc[i] = calibration_.to_adc(i, s.force_n[i]);
  if (format_ == config::frame_format::binary) {
    const auto bytes = core::encode_binary_frame(f);
    out.insert(out.end(), bytes.begin(), bytes.end());
  } else {
    const auto line = core::encode_text_line(f);
    out.insert(out.end(), line.begin(), line.end());
  }
  return true;
}

std::string recording_feed::description() const { return "replay of recording " + path_; }

}  // namespace insoled::server
