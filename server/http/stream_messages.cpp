#include "server/http/stream_messages.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "server/http/activity_export.hpp"
#include "server/http/http_types.hpp"
#include "server/records/activity_json.hpp"
#include "server/records/json_writer.hpp"

namespace insoled::server::http {

namespace {

using nlohmann::json;

// Rounded to 1e-4 (0.1 mN, 0.1 mm): the stream is for charts, not for analysis.
double r4(double v) { return std::round(v * 1e4) / 1e4; }

shared_text text_of(const json& j) { return std::make_shared<const std::string>(json_text(j)); }

}  // namespace

shared_text sample_message(const stream_sample& s) {
  // Written as text (25 times a second per wearer, the daemon's idle cost); keys sorted, as
  // nlohmann-json writes them.
  std::string out;
  out.reserve(420);
  records::json_writer j(out);
  auto xy = [&](const char* k, double x, double y) {
    j.key(k).begin_object().key("x").value(r4(x)).key("y").value(r4(y)).end_object();
  };
  j.begin_object();
  xy("cop_l_m", s.cop_lx_m, s.cop_ly_m);
  xy("cop_m", s.cop_x_m, s.cop_y_m);
  xy("cop_r_m", s.cop_rx_m, s.cop_ry_m);
  j.key("force_n").begin_array();
  for (double f : s.force_n) j.value(r4(f));
  j.end_array();
  j.key("grf_l_n").value(r4(s.grf_l_n));
  j.key("grf_n").value(r4(s.grf_n));
  j.key("grf_r_n").value(r4(s.grf_r_n));
  j.key("probability").value(r4(s.probability));
  j.key("samples").value(static_cast<long long>(s.samples));
  j.key("state").value(records::state_name(s.st));
  j.key("t_s").value(std::round(s.t_s * 1000) / 1000);
  j.key("type").value("sample");
  j.key("walking_probability").value(r4(s.walking_probability));
  j.end_object();
  return std::make_shared<const std::string>(std::move(out));
}

shared_text episode_message(const episode_event& e, const std::string& wearer_id, const core::time_zone& tz) {
  const export_wearer w{wearer_id, {}, &tz};
  const bool started = e.what == episode_event::kind::started;
  return text_of({{"type", "episode"},
                  {"event", started ? "started" : "ended"},
                  {"episode", episode_entry_json(w, {e.episode, started})}});
}

shared_text status_message(const status_snapshot& s, double now_s, double lag_s) {
  const auto& f = s.counters.frames;
  std::string out;
  out.reserve(300);
  records::json_writer j(out);
  j.begin_object();
  j.key("counters").begin_object();
  j.key("crc_errors").value(static_cast<long long>(f.crc_errors));
  j.key("frames").value(static_cast<long long>(f.frames));
  j.key("gaps").value(static_cast<long long>(s.counters.gaps));
  j.key("link_downs").value(static_cast<long long>(s.counters.link_downs));
  j.key("lost_samples").value(static_cast<long long>(f.lost_samples));
  j.end_object();
  j.key("lag_s").value(lag_s);
  j.key("last_sample_t_s");
  if (s.current)
    j.value(s.current->sample.t_s);
  else
    j.null();
  j.key("link").value(to_string(s.link));
  j.key("samples").value(static_cast<long long>(s.samples));
  // The faulty sensors only ([] when all are sound), as the status API's sensor_faults.
  j.key("sensor_faults").begin_array();
  for (std::size_t k = 0; k < core::sensor_count; ++k)
    if (s.sensor_faults.fault[k] != core::sensor_fault::none) {
      j.begin_object();
      j.key("fault").value(core::fault_name(s.sensor_faults.fault[k]));
      j.key("sensor").value(core::sensor_names[k]);
      j.key("since_t_s").value(s.sensor_faults.since_t_s[k]);
      j.end_object();
    }
  j.end_array();
  j.key("state");
  if (s.current)
    j.value(records::state_name(s.current->sample.st));
  else
    j.null();
  j.key("t_s").value(std::round(now_s * 1000) / 1000);
  j.key("type").value("status");
  j.end_object();
  return std::make_shared<const std::string>(std::move(out));
}

shared_text history_message(const std::deque<std::pair<double, shared_text>>& samples,
                            const std::deque<shared_text>& episodes) {
  std::size_t size = 64;
  for (const auto& [t, m] : samples) size += m->size() + 1;
  for (const auto& m : episodes) size += m->size() + 1;
  std::string out;
  out.reserve(size);
  out += "{\"type\":\"history\",\"samples\":[";
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (i) out += ',';
    out += *samples[i].second;
  }
  out += "],\"episodes\":[";
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    if (i) out += ',';
    out += *episodes[i];
  }
  out += "]}";
  return std::make_shared<const std::string>(std::move(out));
}

}  // namespace insoled::server::http
