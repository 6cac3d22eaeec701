#include "server/http/stream_messages.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "server/activity_json.hpp"
#include "server/http/activity_export.hpp"
#include "server/http/http_types.hpp"

namespace insoled::server::http {

namespace {

using nlohmann::json;

// Rounded to 1e-4 (0.1 mN, 0.1 mm): the stream is for charts, not for analysis.
double r4(double v) { return std::round(v * 1e4) / 1e4; }

shared_text text_of(const json& j) { return std::make_shared<const std::string>(json_text(j)); }

}  // namespace

shared_text sample_message(const stream_sample& s) {
  json forces = json::array();
  for (double f : s.force_n) forces.push_back(r4(f));
  return text_of({{"type", "sample"},
                  {"t_s", std::round(s.t_s * 1000) / 1000},
                  {"force_n", std::move(forces)},
                  {"grf_n", r4(s.grf_n)},
                  {"grf_l_n", r4(s.grf_l_n)},
                  {"grf_r_n", r4(s.grf_r_n)},
                  {"cop_m", {{"x", r4(s.cop_x_m)}, {"y", r4(s.cop_y_m)}}},
                  {"cop_l_m", {{"x", r4(s.cop_lx_m)}, {"y", r4(s.cop_ly_m)}}},
                  {"cop_r_m", {{"x", r4(s.cop_rx_m)}, {"y", r4(s.cop_ry_m)}}},
                  {"state", state_name(s.st)},
                  {"probability", r4(s.probability)},
                  {"walking_probability", r4(s.walking_probability)},
                  {"samples", s.samples}});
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
  json j = {{"type", "status"},
            {"t_s", std::round(now_s * 1000) / 1000},
            {"link", to_string(s.link)},
            {"counters",
             {{"frames", f.frames},
              {"crc_errors", f.crc_errors},
              {"lost_samples", f.lost_samples},
              {"link_downs", s.counters.link_downs},
              {"gaps", s.counters.gaps}}},
            {"samples", s.samples},
            {"state", nullptr},
            {"last_sample_t_s", nullptr},
            {"lag_s", lag_s}};
  if (s.current) {
    j["state"] = state_name(s.current->sample.st);
    j["last_sample_t_s"] = s.current->sample.t_s;
  }
  return text_of(j);
}

}  // namespace insoled::server::http
