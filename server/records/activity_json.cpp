#include "server/records/activity_json.hpp"

#include "server/records/json_writer.hpp"

namespace insoled::server::records {

const char* state_name(core::state s) {
  switch (s) {
    case core::state::standing: return "standing";
    case core::state::walking: return "walking";
    case core::state::off_feet: return "off_feet";
  }
  return "unknown";
}

const char* data_quality_name(std::uint16_t faulty_sensors) { return faulty_sensors ? "sensor_fault" : "ok"; }

nlohmann::json faulty_sensors_json(std::uint16_t faulty_sensors) {
  auto out = nlohmann::json::array();
  for (std::size_t k = 0; k < core::sensor_count; ++k)
    if (faulty_sensors & (1u << k)) out.push_back(core::sensor_names[k]);
  return out;
}

nlohmann::json episode_json(const core::episode& e) {
  return {{"state", state_name(e.st)},
          {"start_t_s", e.start_t_s},
          {"end_t_s", e.end_t_s},
          {"duration_s", e.duration_s()},
          {"steps", e.steps},
          {"cadence_spm", e.cadence_spm()},
          {"classifier", e.classifier},
          {"mean_confidence", e.mean_confidence},
          {"gap_s", e.gap_s},
          {"cut_short", e.cut_short},
          {"data_quality", data_quality_name(e.faulty_sensors)},
          {"faulty_sensors", faulty_sensors_json(e.faulty_sensors)}};
}

nlohmann::json gap_json(const core::gap& g) {
  return {{"start_t_s", g.start_t_s}, {"end_t_s", g.end_t_s}, {"duration_s", g.duration_s()}};
}

void write_day(json_writer& out, const core::daily_summary& d, const bool* partial) {
  out.begin_object();
  out.key("bout_longest_s").value(d.bout_longest_s);
  out.key("bout_median_s").value(d.bout_median_s);
  out.key("bout_p90_s").value(d.bout_p90_s);
  out.key("bouts_10_30s").value(d.bouts_10_30s);
  out.key("bouts_30_60s").value(d.bouts_30_60s);
  out.key("bouts_ge60s").value(d.bouts_ge60s);
  out.key("bouts_lt10s").value(d.bouts_lt10s);
  out.key("cadence_spm").value(d.cadence_spm);
  out.key("coverage_s").value(d.coverage_s);
  out.key("date").value(d.date);
  out.key("off_feet_s").value(d.off_feet_s);
  if (partial) out.key("partial").value(*partial);
  out.key("sit_to_stand").value(d.sit_to_stand);
  out.key("standing_s").value(d.standing_s);
  out.key("steps").value(d.steps);
  out.key("tz").value(d.tz);
  out.key("valid").value(d.valid);
  out.key("walking_bouts").value(d.walking_bouts);
  out.key("walking_min_by_hour").begin_array();
  for (double m : d.walking_min_by_hour) out.value(m);
  out.end_array();
  out.key("walking_s").value(d.walking_s);
  out.end_object();
}

nlohmann::json day_json(const core::daily_summary& d) {
  std::string text;
  json_writer w(text);
  write_day(w, d);
  return nlohmann::json::parse(text);
}

nlohmann::json activity_json(const core::activity_record& r) {
  nlohmann::json out = {
      {"episodes", nlohmann::json::array()}, {"gaps", nlohmann::json::array()}, {"days", nlohmann::json::array()}};
  for (const auto& e : r.episodes) out["episodes"].push_back(episode_json(e));
  for (const auto& g : r.gaps) out["gaps"].push_back(gap_json(g));
  for (const auto& d : r.days) out["days"].push_back(day_json(d));
  return out;
}

}  // namespace insoled::server::records
