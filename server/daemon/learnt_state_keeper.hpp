#pragma once
// Keeps what the daemon's pipeline learnt about the wearer and the insole (core::wearer_learnt:
// the off-feet rule's standing load, the swing zeros, the sensor faults) in the daemon's SQLite file
// (db/learnt_state_store.hpp), so that a restart or a crash does not learn it from scratch:
// restored when the keeper is made, saved every save_interval_samples classified samples, when a
// sensor fault is declared or cleared, and at the stop. A configuration of another wearer or insole (identity_of)
// starts afresh and, at its first save, replaces the old row.
//
// Threading: the listener it adds to the status board runs on the link's strand, as does the
// pipeline it reads; save() may be called from any thread once the strand has stopped. Its own
// SQLite connection, used on one thread at a time. Errors are logged, never thrown after the
// constructor: a database that cannot keep the state costs a re-learning, not the daemon. A failing
// save is logged once per reason; it never waits for another writer's lock (busy timeout 0).

#include <cstdint>
#include <memory>
#include <string>

#include "config/daemon_config.hpp"
#include "core/classify/sample_pipeline.hpp"
#include "server/link/status_board.hpp"

namespace insoled::db {
class connection;
}

namespace insoled::server {

// The wearer (id, name, height, group) and the insole (the source: its kind and device, address,
// recording or simulator seed) of a configuration, as one line.
std::string identity_of(const config::daemon_config& c);

class learnt_state_keeper {
 public:
  static constexpr std::uint64_t save_interval_samples = 6000;  // 1 minute at 100 Hz

  // Opens `database` (migrating it), restores the state stored under identity_of(c) into
  // `pipeline` (logging what it found) and adds the periodic save to `status`. `pipeline` must
  // outlive the keeper's last save. Never throws: without the file it only logs.
  learnt_state_keeper(const config::daemon_config& c, core::sample_pipeline& pipeline, status_board& status);
  ~learnt_state_keeper();
  learnt_state_keeper(const learnt_state_keeper&) = delete;
  learnt_state_keeper& operator=(const learnt_state_keeper&) = delete;

  // Saves the pipeline's state now (the stop). REQUIRES: the strand has stopped.
  void save();

 private:
  std::string identity_;
  core::sample_pipeline* pipeline_;
  std::unique_ptr<db::connection> db_;
  std::uint64_t since_save_ = 0;
  core::sensor_fault_array seen_faults_{};  // the faults of the last sample listened to
  std::string last_error_;                  // of the last save, "" when it worked
};

}  // namespace insoled::server
