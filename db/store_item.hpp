#pragma once
// What the episode store writes: closed episodes, gaps, checkpoints of the open episode and
// (optional) compact raw samples. Items are written in the order given.

#include <cstddef>
#include <cstdint>
#include <variant>
#include <vector>

#include "core/daily/episode.hpp"

namespace insoled::db {

// The episode in progress (core::episode_builder::in_progress()). Replaces the previous checkpoint;
// after a crash it is closed as it stands, cut short.
struct checkpoint {
  core::episode open;
};

// The raw samples of one UTC minute, or of part of it, encoded (db/raw_minute_codec.hpp). Rows of
// one minute are told apart by their first sample and never replace each other.
struct raw_minute {
  std::int64_t minute_t_s = 0;  // start of the UTC minute, seconds since the Unix epoch
  double first_t_s = 0;         // host time of the row's first sample
  std::int32_t samples = 0;
  std::vector<std::byte> data;
};

using store_item = std::variant<core::episode, core::gap, checkpoint, raw_minute>;

}  // namespace insoled::db
