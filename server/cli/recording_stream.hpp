#pragma once
// A recording read sample by sample for a command, with the gap rule of METHOD.md section 1
// (core::is_sample_gap), so that a day never has to sit in memory. Shared by `insoled factors`
// and `insoled summarize`.

#include <fstream>
#include <optional>
#include <string>

#include "core/recording/recording_reader.hpp"

namespace insoled::server::cli {

class recording_stream {
 public:
  // Opens `path` and reads its header. Throws std::runtime_error with one line when the file
  // cannot be opened, its header is malformed, or it has no height_m (`what_needs_height` says
  // which part needs the sensor geometry, for the message).
  recording_stream(const std::string& path, const std::string& what_needs_height);

  const core::recording_header& header() const { return reader_.header(); }
  double height_m() const { return *reader_.header().height_m; }

  // The next sample and whether samples were lost just before it. False at the end; throws
  // std::runtime_error (FILE:LINE:COLUMN: ...) on a malformed row.
  bool next(core::recorded_sample& s, bool& gap_before);

 private:
  std::ifstream file_;
  core::recording_reader reader_;
  std::optional<double> previous_t_s_;
};

}  // namespace insoled::server::cli
