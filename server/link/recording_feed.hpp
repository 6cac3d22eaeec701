#pragma once
// Replay of a recording (PROTOCOL.md section 5): its calibrated forces turned back into ADC counts
// (the inverse of the calibration, so saturation is real) and framed as the insole would send
// them, seq 0, 1, 2, ... and t_ms from t_s. Read one sample at a time: a day never sits in memory.
// A format error ends the stream early, with a warning in the log.

#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "config/daemon_config.hpp"
#include "core/insole/calibration.hpp"
#include "core/recording/recording_reader.hpp"
#include "server/link/chunk_feed.hpp"

namespace insoled::server {

class recording_feed final : public chunk_feed {
 public:
  recording_feed(std::string path, config::frame_format format, core::calibration cal = {});

  boost::system::error_code open() override;
  bool next(std::vector<std::uint8_t>& out) override;
  std::string description() const override;

 private:
  std::string path_;
  config::frame_format format_;
  core::calibration calibration_;
  std::ifstream in_;
  std::unique_ptr<core::recording_reader> reader_;
  std::uint16_t seq_ = 0;
};

}  // namespace insoled::server
