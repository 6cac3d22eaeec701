#pragma once
// The daemon's raw samples (storage.raw_samples): each sample's host time and ADC counts go into
// the row of its UTC minute, encoded as they come (db/raw_minute_codec.hpp); the row is handed to
// the storage thread (db::episode_writer, batched with the episodes) when a sample of a later
// minute arrives, when it holds max_row_samples, or at finish().

#include <cstdint>
#include <optional>

#include "core/insole/calibration.hpp"
#include "db/episode_writer.hpp"
#include "db/raw_minute_codec.hpp"

namespace insoled::db {

class raw_minute_recorder {
 public:
  // A row never holds more than this (a source sending far faster than 100 Hz gets more rows).
  static constexpr std::uint32_t max_row_samples = 30000;

  // Lifetime: `writer` must outlive the recorder. `period_us`: the nominal sample period.
  explicit raw_minute_recorder(episode_writer& writer, std::uint32_t period_us = 10000)
      : writer_(writer), encoder_(period_us) {}

  // One sample; a few operations, never blocks on SQLite. A sample not later than the previous
  // one is dropped and counted, so that rows stay in time order. Called on one thread only.
  void push(double t_s, const core::adc_array& adc);
  // Hands the row in progress to the writer (at a clean stop).
  void finish();

  std::uint64_t dropped_samples() const { return dropped_; }
  std::uint64_t refused_rows() const { return refused_; }  // the writer's queue was full

 private:
  episode_writer& writer_;
  raw_minute_encoder encoder_;
  std::int64_t minute_t_s_ = 0;  // of the row in progress
  std::optional<double> last_t_s_;
  std::uint64_t dropped_ = 0, refused_ = 0;
};

}  // namespace insoled::db
