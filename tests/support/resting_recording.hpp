#pragma once
// A recording of feet resting lightly in shoes (1 N on every sensor, 100 Hz, no state column) of a
// wearer of `height_m` (a replay's wearer, server/link/source_factory.hpp): no strides and nothing
// to learn from, for tests that restart a daemon on a recording that must change nothing it learnt.

#include <string>

#include "core/recording/recording_writer.hpp"

namespace insoled::test {

inline void write_resting_recording(const std::string& path, int samples = 300, double height_m = 1.70) {
  core::recording rec;
  rec.header.height_m = height_m;
  rec.header.has_state_column = false;
  for (int k = 0; k < samples; ++k) {
    core::recorded_sample s;
    s.t_s = k * 0.01;
    s.force_n.fill(1.0);
    rec.samples.push_back(s);
  }
  core::write_recording(path, rec);
}

}  // namespace insoled::test
