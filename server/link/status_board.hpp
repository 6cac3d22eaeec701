#pragma once
// The daemon's live status for the other parts (status API, live stream): link state, counters,
// the latest classified sample, uptime. Written by the link's strand, read from any thread.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/classify/sample_pipeline.hpp"
#include "core/daily/episode.hpp"
#include "server/link/link_status.hpp"

namespace insoled::server {

// An episode the episode builder opened (as far as it is known then) or closed.
struct episode_event {
  enum class kind { started, ended } what = kind::started;
  core::episode episode;
};

struct status_snapshot {
  link_state link = link_state::connecting;
  std::string source;      // "serial /dev/rfcomm0 at 115200 baud"
  std::string last_error;  // why the link last went down ("" when it never did), or finished
  // The source replays stored data on its own timeline (a recording or a capture): `current` and
  // every time stamp are the recording's time, not the host's.
  bool replay = false;
  // Published once per read, after the samples of its frames (and their listeners): a snapshot
  // taken meanwhile has `samples` ahead of counters.frames.frames by up to one read's frames.
  // counters.frames.frames == N therefore implies that N samples were published and listened to.
  link_counters counters;
  std::string method;                            // classifier: "ann", "tam" or "cop_w"
  std::uint64_t samples = 0;                     // classified since start
  std::optional<core::pipeline_sample> current;  // the latest one (state, probability, forces)
  std::optional<core::episode> open_episode;     // the episode in progress, as it was when it started
  // Per sensor, its fault and since when (core/signal/sensor_faults.hpp; since_t_s in the
  // samples' time): the latest sample's, or what was restored at the start before any sample.
  core::sensor_fault_state sensor_faults;
  double uptime_s = 0;
};

// The log line of sensor `k` going from `was` to `now` ("sensor fault: l_heel dead since
// 2026-12-17T06:01:02Z" or "sensor fault cleared: l_heel (dead since ...)").
std::string fault_change_line(std::size_t k, const core::sensor_fault_state& was, const core::sensor_fault_state& now);

class status_board {
 public:
  // `start_s`: host time (host_now_s) the daemon started.
  status_board(double start_s, std::string source, std::string method);

  // Called on the link's strand only.
  void set_link(link_state s, std::string_view error = {});
  void set_counters(const link_counters& c);
  void set_replay(bool replay);
  // Stores `s` as the current sample, then calls every listener with it (outside the lock). A
  // sensor whose fault changed with it is one log line (fault_change_line).
  void publish(const core::pipeline_sample& s);
  // The sensor faults restored at the start (before the link starts; not logged as a change).
  void set_sensor_faults(const core::sensor_fault_state& f);

  // Records the event (open_episode), then calls every episode listener with it.
  void publish_episode(const episode_event& e);

  // Any thread.
  status_snapshot snapshot(double now_s) const;

  // Waits until `done(snapshot)` holds or `deadline` passes; true when it holds. Wakes on every
  // change (for long-polling clients and tests). Any thread but the strand.
  bool wait_until(const std::function<bool(const status_snapshot&)>& done,
                  std::chrono::steady_clock::time_point deadline) const;

  // A listener runs on the publishing thread for every sample, so it must be quick and must not
  // block (post work elsewhere). REQUIRES: added before the link starts.
  using listener = std::function<void(const core::pipeline_sample&)>;
  void add_listener(listener l) { listeners_.push_back(std::move(l)); }
  // The same for episode events.
  using episode_listener = std::function<void(const episode_event&)>;
  void add_episode_listener(episode_listener l) { episode_listeners_.push_back(std::move(l)); }

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  double start_s_;
  status_snapshot status_;
  std::vector<listener> listeners_;
  std::vector<episode_listener> episode_listeners_;
};

}  // namespace insoled::server
