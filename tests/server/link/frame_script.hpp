#pragma once
// A scripted insole stream for link tests: the samples of a known day (standing, walking, off
// feet), framed as the insole sends them with the faults of a Bluetooth link mixed in (garbage
// between frames, frames with a bad CRC, samples never sent), and what should come out of it.

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "core/classify/method.hpp"
#include "core/classify/model.hpp"
#include "core/recording/recording.hpp"
#include "core/wire/raw_frame.hpp"

namespace insoled::test {

// The frame of device sample k (t_ms = k * 10, seq = k mod 65536): 3 s standing, 4 s walking,
// 2 s standing, 2 s off feet, repeated.
core::raw_frame scripted_frame(std::uint64_t k);

// `seconds` of the scripted day as a recording (forces from the default calibration, no state
// column, height 1.70 m) whose header starts it at `start_iso` ("2026-12-06T08:00:00Z").
core::recording scripted_recording(double seconds, const std::string& start_iso);

struct wire_segment {
  std::string bytes;                       // what goes on the wire
  std::vector<core::raw_frame> delivered;  // the good frames in it, in order
  std::uint64_t garbage_bytes = 0;         // bytes outside any frame
  std::uint64_t corrupted = 0;             // frames sent with a bad CRC (32 skipped bytes each)
  std::uint64_t lost = 0;                  // samples missing from the seq sequence
};

struct fault_plan {
  bool garbage = true;  // 1-20 garbage bytes (never 0xA5) before every 37th frame
  bool corrupt = true;  // every 101st frame sent with a bad CRC
  bool drop = true;     // every 251st frame and the two after it never sent
};

// Samples first_k .. first_k + count - 1 on the wire with the faults of `plan`.
wire_segment make_wire_segment(std::uint64_t first_k, std::uint64_t count, const fault_plan& plan = {},
                               std::uint32_t seed = 1);

// What the classifier run offline says about the delivered frames: the frames as a recording
// (t_s from t_ms, forces from the default calibration) through classify_recording.
std::vector<core::state> offline_states(const std::vector<core::raw_frame>& delivered, const core::model& m,
                                        core::classifier_method method, double height_m = 1.70);

}  // namespace insoled::test
