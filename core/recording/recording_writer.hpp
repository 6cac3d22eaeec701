#pragma once
// Writes a recording (PROTOCOL.md section 5) one sample at a time. Numbers are written in the
// shortest form that reads back to the same double (std::to_chars), so reading a written recording
// gives bit-identical values.

#include <ostream>
#include <string>

#include "core/base/text_buffer.hpp"
#include "core/recording/recording.hpp"

namespace insoled::core {

class recording_writer {
 public:
  // `out` must outlive the writer. Bytes are buffered; flush() or the destructor hands them on.
  // Failures show in the stream's state, as with any ostream.
  explicit recording_writer(std::ostream& out);
  recording_writer(const recording_writer&) = delete;
  recording_writer& operator=(const recording_writer&) = delete;

  // "# insole-recording: 1", then subject, group and height_m when set, fs_hz, the extras in key
  // order, and the header row (with state when h.has_state_column).
  // REQUIRES: called once, before write(); h.version == 1; no value holds a line end or begins or
  // ends with a blank; extra keys are not empty, hold no ':' or line end and are no known key.
  void write_header(const recording_header& h);

  // One row. Without a state column s.reference is not written.
  // REQUIRES: write_header() was called; t_s finite, >= 0 and greater than in the row before;
  // forces finite and >= 0 N; the reference written as its code, or an empty field.
  void write(const recorded_sample& s);

  // Hands the buffered bytes to the stream and flushes the stream.
  void flush();

 private:
  text_buffer out_;  // its destructor flushes and never throws
  bool has_state_column_ = true;
};

// Writes the whole recording to `path`. Throws std::runtime_error when the file cannot be written.
void write_recording(const std::string& path, const recording& rec);

}  // namespace insoled::core
