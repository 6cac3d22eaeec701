#pragma once
// What the episode store writes: closed episodes, gaps, checkpoints of the open episode and
// (optional) compact raw samples. Items are written in the order given.

#include <cstddef>
#include <cstdint>
#include <variant>
#include <vector>

#include "core/episode.hpp"

namespace insoled::db {

// The episode in progress (core::episode_builder::in_progress()). Replaces the previous checkpoint;
// after a crash it is closed as it stands, cut short.
struct checkpoint {
  core::episode open;
};

// One minute of raw samples in a format the caller defines (for example packed frames).
struct raw_minute {
  std::int64_t minute_t_s = 0;  // start of the UTC minute, seconds since the Unix epoch
  std::int32_t samples = 0;
  std::vector<std::byte> data;
};

using store_item = std::variant<core::episode, core::gap, checkpoint, raw_minute>;

}  // namespace insoled::db
