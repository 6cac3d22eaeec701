#pragma once
// The daemon's storage (docs/episodes.md) as a sample_sink: each classified sample goes to the episode
// builder (db::episode_recorder, on the link's strand, never blocking, with the rules of
// `episodes.*`) and from there to the storage thread (db::episode_writer), with a checkpoint of
// the episode in progress every storage.checkpoint_interval_s. With storage.raw_samples the
// frame's ADC counts also go into rows of a minute (db::raw_minute_recorder), through the same
// thread. The writer logs through the daemon's log. With uplink.url set, the file's outbox triggers
// are turned on (db/outbox.hpp: every record stored is queued for the hub in its transaction),
// else off.

#include <optional>
#include <string>

#include "config/daemon_config.hpp"
#include "db/episode_recorder.hpp"
#include "db/episode_writer.hpp"
#include "db/raw_minute_recorder.hpp"
#include "server/daemon/database_lock.hpp"
#include "server/link/sample_sink.hpp"
#include "server/link/status_board.hpp"

namespace insoled::server {

class storage_sink final : public sample_sink {
 public:
  // Opens c.storage.database (creating, migrating, recovering it) and starts the storage thread.
  // Throws std::runtime_error (one line) for a database that cannot be opened or created, or a
  // time zone that cannot be loaded. Later failures are retried and logged, never fatal.
  // `classifier` names the method in the stored episodes. Episodes opened and closed are
  // published on `status` (may be null; must outlive the sink).
  storage_sink(const config::daemon_config& c, const std::string& classifier, status_board* status = nullptr);

  void on_frame(const core::raw_frame& frame, double t_s) override {
    if (raw_) raw_->push(t_s, frame.adc);
  }
  void on_sample(const core::pipeline_sample& s) override { publish(recorder_.push(s.sample)); }
  // Holes reach the episode builder through the samples' gap_before; nothing more to do here.
  void on_gap(double, double) override {}
  // Closes the episode in progress (cut short) and the raw minute in progress.
  void on_stream_end() override;
  // Closes the episode in progress (cut short), writes what is queued (a failing write is retried
  // for at most 2 s) and stops the storage thread; false when anything accepted was not stored.
  bool flush() override;
  // The storage thread's counters and state (any thread).
  db::writer_stats stats() const { return writer_.stats(); }

 private:
  // Publishes step's closed episode and a newly opened one on status_.
  void publish(const core::builder_step& step);

  database_lock lock_;  // first: held before the writer opens (and recovers) anything
  db::episode_writer writer_;
  db::episode_recorder recorder_;
  std::optional<db::raw_minute_recorder> raw_;  // when storage.raw_samples
  status_board* status_;
  std::optional<double> open_start_t_s_;  // of the open episode last published
};

}  // namespace insoled::server
