#pragma once
// Replay of a recording (PROTOCOL.md section 5): its calibrated forces turned back into ADC counts
// (the inverse of the calibration, so saturation is real) and framed as the insole would send
// them. Read one sample at a time: a day never sits in memory.
//
// The timeline is the recording's own: t_ms counts from the first sample, seq advances by the
// samples a hole in t_s leaves out (so the link sees the hole as lost samples), and the first
// sample's wall-clock time is the header's `# start:` (else `start_t_s`, else the moment of the
// first open) plus its t_s. With `loop`, the end of the file starts it again, each pass one
// sample period after the last, the seq and t_ms continuing; without, the end of the file is the
// end of the stream for good (finished()). A malformed file (its header at open, or a row) also
// ends it for good, finished() naming file, line and column; the samples before a bad row are
// replayed once.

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
  // `start_t_s`: when the recording began (s since the Unix epoch) if its header does not say.
  recording_feed(std::string path, config::frame_format format, core::calibration cal = {},
                 std::optional<double> start_t_s = std::nullopt, bool loop = false);

  boost::system::error_code open() override;
  bool next(std::vector<std::uint8_t>& out) override;
  std::string description() const override;
  std::optional<double> timeline_start_s() const override { return timeline_start_s_; }
  std::optional<std::string> finished() const override { return finished_; }

 private:
  // Opens the file and reads its header and first sample into pending_; false (finished_ or
  // an errno in `ec` set) when it cannot.
  bool start_pass(boost::system::error_code& ec);
  bool end_of_pass();  // at the end of the file: loops or finishes; true when a sample is pending

  std::string path_;
  config::frame_format format_;
  core::calibration calibration_;
  std::optional<double> configured_start_t_s_;
  bool loop_;
  std::ifstream in_;
  std::unique_ptr<core::recording_reader> reader_;
  std::optional<core::recorded_sample> pending_;  // read, not yet framed
  std::optional<double> timeline_start_s_;
  std::optional<std::string> finished_;
  double first_t_s_ = 0;      // t_s of the file's first sample
  double pass_offset_s_ = 0;  // timeline position of the current pass's first sample
  double last_time_s_ = 0;    // timeline position of the last sample framed (from the first)
  double period_s_ = 0.01;
  std::uint16_t seq_ = 0;
  bool framed_any_ = false;
};

}  // namespace insoled::server
