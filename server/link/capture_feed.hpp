#pragma once
// Replay of a captured stream: the bytes exactly as an insole sent them (binary frames or text
// lines, garbage included), one sample's worth at a time: 32 bytes, or up to and including the
// next newline (at most 258 bytes, so a capture without newlines still moves on).
//
// The timeline is the capture's own: its first frame is stamped `start_t_s` (else the moment of
// the first open) and the others by the device clock since it, whatever the speed of the replay.
// The end of the file is the end of the stream for good (finished()).

#include <fstream>
#include <optional>
#include <string>

#include "config/daemon_config.hpp"
#include "server/link/chunk_feed.hpp"

namespace insoled::server {

class capture_feed final : public chunk_feed {
 public:
  // `start_t_s`: the wall-clock time of the first frame, s since the Unix epoch.
  capture_feed(std::string path, config::frame_format format, std::optional<double> start_t_s = std::nullopt);

  boost::system::error_code open() override;
  bool next(std::vector<std::uint8_t>& out) override;
  std::string description() const override;
  std::optional<double> timeline_start_s() const override { return timeline_start_s_; }
  std::optional<std::string> finished() const override { return finished_; }

 private:
  std::string path_;
  config::frame_format format_;
  std::ifstream in_;
  std::optional<double> configured_start_t_s_, timeline_start_s_;
  std::optional<std::string> finished_;
};

}  // namespace insoled::server
