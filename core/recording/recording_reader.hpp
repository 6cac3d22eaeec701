#pragma once
// Reads a recording (PROTOCOL.md section 5) one sample at a time, so that a day of samples never
// has to sit in memory, and stops at the first problem with its file, line and column.
//
// The rules, beyond PROTOCOL.md: every "#" line is "# key: value" and comes before the header row;
// known keys are checked (insole-recording must be 1, group healthy or patient, height_m and fs_hz
// positive numbers; start is kept as text), a key given twice is an error,
// other keys go to header().extra. A missing
// "# insole-recording" line reads as version 1. The header row is exactly t_s and the ten sensor
// names, optionally followed by state. Every row has exactly that many fields; t_s is >= 0 and
// strictly increasing; forces are finite and >= 0 N (a negative force is an error, not clamped);
// state is empty, 0, 1 or 2. The rows come at fs_hz: no step between rows is shorter than
// 0.9/fs_hz, and among the first 20 steps (or all, for a file of 5 to 20) one is 1/fs_hz within
// 10 % (longer steps are holes, but a file of nothing else has a wrong fs_hz). Forces are at
// most max_force_n, height_m is within the sensor geometry's min_height_m..max_height_m. Lines end in "\n" or "\r\n";
// the last newline may be missing; blank lines are allowed only at the end. A header row with no samples after it is a
// valid, empty recording. Nothing is skipped: anything else is an error.

#include <cstdint>
#include <istream>
#include <optional>
#include <string>

#include "core/recording/line_reader.hpp"
#include "core/recording/recording.hpp"
#include "core/recording/recording_error.hpp"
#include "core/recording/recording_header_parser.hpp"

namespace insoled::core {

class recording_reader {
 public:
  // `in` must outlive the reader; `name` names the recording in errors (usually its path).
  recording_reader(std::istream& in, std::string name);

  // Reads the comment lines and the header row. False on a problem (error() says which). Once
  // called, later calls read nothing and return the same.
  bool read_header();

  // Complete once read_header() returned true.
  const recording_header& header() const { return header_parser_.header(); }

  // The next sample, reading the header first if read_header() was not called. False at the end
  // or on a problem; error() tells them apart. After false, every call returns false.
  bool next(recorded_sample& out);

  const std::optional<recording_error>& error() const { return error_; }

  // 1-based number of the line last read (0 before the first).
  std::uint64_t line() const { return lines_.line(); }

 private:
  enum class phase { header, samples, done };

  bool fail(std::uint64_t line, line_problem problem);
  bool fail_rate();  // the rows are not at fs_hz

  line_reader lines_;
  std::string name_;
  recording_header_parser header_parser_;
  phase phase_ = phase::header;
  bool header_ok_ = false;
  std::optional<recording_error> error_;
  std::optional<double> last_t_s_;
  std::uint64_t rows_ = 0;  // sample rows read
  // The rate check: within the first steps_to_see_one_period steps between rows (or all of them,
  // when a file has at least min_steps_to_judge_rate but fewer) one must be a period (10 %).
  static constexpr std::uint64_t steps_to_see_one_period = 20, min_steps_to_judge_rate = 5;
  std::uint64_t steps_ = 0;
  bool saw_one_period_ = false;
  double min_step_s_ = 1e300;
  std::uint64_t pending_blank_line_ = 0;  // first of a run of blank lines, 0 when none
};

// The whole recording in memory. Throws recording_format_error on the first problem, or when the
// file cannot be opened (then error().line == 0).
recording read_recording(const std::string& path);
recording read_recording(std::istream& in, const std::string& name);

}  // namespace insoled::core
