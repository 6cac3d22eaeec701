#include "server/http/status_json.hpp"

#include <algorithm>

#include "server/http/time_text.hpp"
#include "server/records/activity_json.hpp"

namespace insoled::server::http {

namespace {

using nlohmann::json;

json link_json(const status_snapshot& s) {
  const auto& f = s.counters.frames;
  return {{"state", to_string(s.link)},
          {"source", s.source},
          {"last_error", s.last_error},
          {"counters",
           {{"frames", f.frames},
            {"crc_errors", f.crc_errors},
            {"bad_version", f.bad_version},
            {"out_of_range", f.out_of_range},
            {"bad_lines", f.bad_lines},
            {"bytes_skipped", f.bytes_skipped},
            {"lost_samples", f.lost_samples},
            {"connects", s.counters.connects},
            {"open_failures", s.counters.open_failures},
            {"link_downs", s.counters.link_downs},
            {"silences", s.counters.silences},
            {"gaps", s.counters.gaps},
            {"gap_s", s.counters.gap_s}}}};
}

// The faulty sensors only, in sensor order: [] when every sensor is sound.
json sensor_faults_json(const core::sensor_fault_state& f, const core::time_zone& tz) {
  auto out = json::array();
  for (std::size_t k = 0; k < core::sensor_count; ++k)
    if (f.fault[k] != core::sensor_fault::none)
      out.push_back({{"sensor", core::sensor_names[k]},
                     {"fault", core::fault_name(f.fault[k])},
                     {"since_t_s", f.since_t_s[k]},
                     {"since", iso_local(f.since_t_s[k], tz)}});
  return out;
}

// The storage thread: "ok" while writing works, "failing" while a write is being retried (the
// items are kept), "none" without storage (and at the hub, which stores in PostgreSQL).
json storage_json(const wearer_view& w) {
  if (!w.storage) return {{"state", "none"}};
  const auto s = w.storage();
  return {{"state", s.failing ? "failing" : "ok"}, {"last_error", s.last_error}, {"committed", s.committed},
          {"waiting", s.accepted - s.committed},   {"refused", s.rejected},      {"failed_attempts", s.failures}};
}

}  // namespace

json status_document(const wearer_view& w, const status_snapshot& s, const std::string& version, double now_s) {
  json current = nullptr;
  if (s.current) {
    const auto& c = *s.current;
    current = {{"state", records::state_name(c.sample.st)},    {"probability", c.sample.confidence},
               {"walking_probability", c.walking_probability}, {"t_s", c.sample.t_s},
               {"time", iso_local(c.sample.t_s, w.tz)},        {"age_s", now_s - c.sample.t_s}};
  }
  json open = nullptr;
  if (s.open_episode) {
    const auto& e = *s.open_episode;
    open = {{"state", records::state_name(e.st)},
            {"start_t_s", e.start_t_s},
            {"start", iso_local(e.start_t_s, w.tz)},
            {"duration_s", std::max(0.0, (s.current ? s.current->sample.t_s : now_s) - e.start_t_s)}};
  }
  return {{"wearer_id", w.id},
          {"link", link_json(s)},
          {"method", s.method},
          {"lag_s", w.lag_s},
          {"max_lag_s", w.max_lag_s},
          {"samples", s.samples},
          {"current", std::move(current)},
          {"episode_in_progress", std::move(open)},
          {"sensor_faults", sensor_faults_json(s.sensor_faults, w.tz)},
          {"storage", storage_json(w)},
          {"uptime_s", s.uptime_s},
          {"version", version}};
}

}  // namespace insoled::server::http
