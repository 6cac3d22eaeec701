#include "server/link/recording_feed.hpp"

#include <cerrno>
#include <cmath>

#include "core/daily/wall_time.hpp"
#include "core/wire/frame_encoder.hpp"
#include "server/base/host_clock.hpp"
#include "server/base/log.hpp"

namespace insoled::server {

namespace {

constexpr double insole_rate_hz = 100;  // PROTOCOL.md section 1: the daemon's pipeline runs at it

}  // namespace

recording_feed::recording_feed(std::string path, config::frame_format format, core::calibration cal,
                               std::optional<double> start_t_s, bool loop)
    : path_(std::move(path)),
      format_(format),
      calibration_(std::move(cal)),
      configured_start_t_s_(start_t_s),
      loop_(loop) {}

bool recording_feed::start_pass(boost::system::error_code& ec) {
  reader_.reset();
  pending_.reset();
  in_ = std::ifstream(path_, std::ios::binary);
  if (!in_) {
    ec = {errno ? errno : ENOENT, boost::system::system_category()};
    return false;
  }
  reader_ = std::make_unique<core::recording_reader>(in_, path_);
  core::recorded_sample s;
  if (!reader_->read_header()) {
    finished_ = reader_->error()->what();
  } else if (reader_->header().fs_hz != insole_rate_hz) {
    finished_ = path_ + ": fs_hz " + std::to_string(reader_->header().fs_hz).substr(0, 6) +
                ", a replay needs the insole's 100 Hz (PROTOCOL.md section 1)";
  } else if (!reader_->next(s)) {
    finished_ = reader_->error() ? reader_->error()->what() : path_ + ": no samples";
  } else {
    pending_ = s;
    return true;
  }
  ec = {EINVAL, boost::system::system_category()};
  return false;
}

boost::system::error_code recording_feed::open() {
  finished_.reset();
  boost::system::error_code ec;
  if (!start_pass(ec)) return ec;
  const auto& h = reader_->header();
  period_s_ = 1 / h.fs_hz;
  first_t_s_ = pending_->t_s;
  pass_offset_s_ = 0;
  last_time_s_ = 0;
  seq_ = 0;
  framed_any_ = false;
  std::optional<double> header_start_s;
  if (!h.start.empty()) {
    header_start_s = core::parse_instant(h.start);
    if (!header_start_s) {
      finished_ = path_ +
                  ": # start: expected an ISO-8601 time with Z or an offset such as 2026-12-16T08:00:00Z, got \"" +
                  h.start + "\"";
      return {EINVAL, boost::system::system_category()};
    }
  }
  const double start_s = header_start_s          ? *header_start_s
                         : configured_start_t_s_ ? *configured_start_t_s_
                                                 : host_now_s();
  timeline_start_s_ = start_s + first_t_s_;
  return {};
}

bool recording_feed::end_of_pass() {
  if (reader_ && reader_->error()) {
    finished_ = reader_->error()->what();
    log(log_level::error, "replay: ", *finished_, "; the replay stops here");
    return false;
  }
  if (!loop_) {
    finished_ = "end of the recording";
    return false;
  }
  boost::system::error_code ec;
  if (!start_pass(ec)) {
    if (!finished_) finished_ = path_ + ": cannot open again: " + ec.message();
    return false;
  }
  // The next pass starts one sample period after the last sample of this one.
  pass_offset_s_ = last_time_s_ + period_s_ - (pending_->t_s - first_t_s_);
  return true;
}

bool recording_feed::next(std::vector<std::uint8_t>& out) {
  if (finished_ || !reader_) return false;
  if (!pending_) {
    core::recorded_sample s;
    if (reader_->next(s))
      pending_ = s;
    else if (!end_of_pass())
      return false;
  }
  const core::recorded_sample s = *pending_;
  pending_.reset();
  const double time_s = pass_offset_s_ + (s.t_s - first_t_s_);  // since the first sample, s
  // A hole in t_s is samples the insole did not deliver: seq skips them, as on the wire.
  const long steps = framed_any_ ? std::max(1L, std::lround((time_s - last_time_s_) / period_s_)) : 0;
  seq_ = static_cast<std::uint16_t>(seq_ + steps);
  last_time_s_ = time_s;
  framed_any_ = true;
  core::raw_frame f;
  f.flags = core::flag_left_link_up;
  f.seq = seq_;
  f.t_ms = static_cast<std::uint32_t>(std::llround(time_s * 1000));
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
