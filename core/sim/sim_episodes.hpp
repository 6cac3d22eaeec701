#pragma once
// The ground-truth episode list of a simulation: runs of one reference state, with what the
// wearer was doing at the start and the steps of walking episodes. Streaming, O(1) memory.

#include <optional>
#include <string_view>

#include "core/sim/simulator.hpp"

namespace insoled::core {

struct sim_episode {
  double start_s = 0;  // first sample's time
  double end_s = 0;    // time just after the last sample (start of the next episode)
  std::int8_t state = 0;
  activity_kind activity = activity_kind::stand;  // of the first sample
  int steps = 0;                                  // heel strikes inside the episode
};

std::string_view to_string(activity_kind k);  // "stand", "walk", "sit", ...

// Not thread-safe.
class episode_tracker {
 public:
  // REQUIRES: fs_hz > 0.
  explicit episode_tracker(double fs_hz) : dt_s_(1.0 / fs_hz) {}

  // Adds a sample; returns the episode that it ended, if its state differs from the one before.
  std::optional<sim_episode> push(const sim_sample& s);

  // The episode still open after the last sample, if any.
  std::optional<sim_episode> finish();

 private:
  double dt_s_;
  bool open_ = false;
  sim_episode current_{};
  double last_t_s_ = 0;
};

}  // namespace insoled::core
