#pragma once
// The recording format of PROTOCOL.md section 5: calibrated samples with an optional reference
// state, as held in memory.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/insole/sensor_layout.hpp"

namespace insoled::core {

// State codes of PROTOCOL.md section 6.
enum class state : std::int8_t { standing = 0, walking = 1, off_feet = 2 };

// The largest force an insole can report (PROTOCOL.md section 4: F0 * 4094 / (4095 - 4094) with
// the default F0 = 25 N); a recorded force above it is an error.
inline constexpr double max_force_n = 25.0 * 4094;

struct recorded_sample {
  double t_s = 0;         // seconds from the start of the recording
  force_array force_n{};  // sensor order
  // The recording's `state` column: the reference label. Empty (an empty field, or no state
  // column) where the recording has no label.
  std::optional<state> reference;
};

struct recording_header {
  int version = 1;                 // `# insole-recording: N`
  std::string subject;             // empty when absent
  std::string group;               // "healthy", "patient" or empty when absent
  std::optional<double> height_m;  // absent is an error only for what needs the geometry
  double fs_hz = 100;              // `# fs_hz:`, 100 when absent
  // `# start:` as given: the wall-clock time of t_s = 0, ISO-8601 with Z or an offset; empty when
  // the recording does not say. Read with core::parse_instant (core/daily/wall_time.hpp) by what
  // stores the recording, which reports a start that is not such a time.
  std::string start;
  bool has_state_column = true;              // whether the header row ends in `state`
  std::map<std::string, std::string> extra;  // every other `# key: value`, kept in order of key
};

struct recording {
  std::string name;  // where it came from (file path), for messages
  recording_header header;
  std::vector<recorded_sample> samples;
};

}  // namespace insoled::core
