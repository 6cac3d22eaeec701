#include "server/link/status_board.hpp"

#include <utility>

#include "server/base/log.hpp"
#include "server/base/utc_text.hpp"

namespace insoled::server {

std::string_view to_string(link_state s) {
  switch (s) {
    case link_state::connecting: return "connecting";
    case link_state::up: return "up";
    case link_state::down: return "down";
    case link_state::stopped: return "stopped";
    case link_state::finished: return "finished";
  }
  return "?";
}

status_board::status_board(double start_s, std::string source, std::string method) : start_s_(start_s) {
  status_.source = std::move(source);
  status_.method = std::move(method);
}

void status_board::set_replay(bool replay) {
  {
    std::lock_guard lock(mutex_);
    status_.replay = replay;
  }
  changed_.notify_all();
}

void status_board::set_link(link_state s, std::string_view error) {
  std::lock_guard lock(mutex_);
  status_.link = s;
  if (!error.empty()) status_.last_error = error;
  changed_.notify_all();
}

void status_board::set_counters(const link_counters& c) {
  std::lock_guard lock(mutex_);
  status_.counters = c;
  changed_.notify_all();
}

std::string fault_change_line(std::size_t k, const core::sensor_fault_state& was, const core::sensor_fault_state& now) {
  const std::string name(core::sensor_names[k]);
  if (now.fault[k] == core::sensor_fault::none)
    return "sensor fault cleared: " + name + " (" + std::string(core::fault_name(was.fault[k])) + " since " +
           utc_text(was.since_t_s[k]) + ")";
  return "sensor fault: " + name + " " + std::string(core::fault_name(now.fault[k])) + " since " +
         utc_text(now.since_t_s[k]);
}

void status_board::set_sensor_faults(const core::sensor_fault_state& f) {
  {
    std::lock_guard lock(mutex_);
    status_.sensor_faults = f;
  }
  changed_.notify_all();
}

void status_board::publish(const core::pipeline_sample& s) {
  core::sensor_fault_state was;
  {
    std::lock_guard lock(mutex_);
    status_.current = s;
    ++status_.samples;
    was = status_.sensor_faults;
    status_.sensor_faults = s.sensor_faults;
  }
  changed_.notify_all();
  if (was.fault != s.sensor_faults.fault)
    for (std::size_t k = 0; k < core::sensor_count; ++k)
      if (was.fault[k] != s.sensor_faults.fault[k])
        log(s.sensor_faults.fault[k] == core::sensor_fault::none ? log_level::info : log_level::warning,
            fault_change_line(k, was, s.sensor_faults));
  for (const auto& l : listeners_) l(s);
}

void status_board::publish_episode(const episode_event& e) {
  {
    std::lock_guard lock(mutex_);
    if (e.what == episode_event::kind::started)
      status_.open_episode = e.episode;
    else if (status_.open_episode && status_.open_episode->start_t_s <= e.episode.start_t_s)
      status_.open_episode.reset();
  }
  changed_.notify_all();
  for (const auto& l : episode_listeners_) l(e);
}

status_snapshot status_board::snapshot(double now_s) const {
  std::lock_guard lock(mutex_);
  status_snapshot out = status_;
  out.uptime_s = now_s - start_s_;
  return out;
}

bool status_board::wait_until(const std::function<bool(const status_snapshot&)>& done,
                              std::chrono::steady_clock::time_point deadline) const {
  std::unique_lock lock(mutex_);
  return changed_.wait_until(lock, deadline, [&] { return done(status_); });
}

}  // namespace insoled::server
