#include "server/cli/activity_json.hpp"

namespace insoled::server {

const char* state_name(core::state s) {
  switch (s) {
    case core::state::standing: return "standing";
    case core::state::walking: return "walking";
    case core::state::off_feet: return "off_feet";
  }
  return "unknown";
}

nlohmann::json episode_json(const core::episode& e) {
  return {{"state", state_name(e.st)},          {"start_t_s", e.start_t_s},
          {"end_t_s", e.end_t_s},               {"duration_s", e.duration_s()},
          {"steps", e.steps},                   {"cadence_spm", e.cadence_spm()},
          {"classifier", e.classifier},         {"mean_confidence", e.mean_confidence},
          {"gap_s", e.gap_s},                   {"cut_short", e.cut_short}};
}

nlohmann::json gap_json(const core::gap& g) {
  return {{"start_t_s", g.start_t_s}, {"end_t_s", g.end_t_s}, {"duration_s", g.duration_s()}};
}

nlohmann::json day_json(const core::daily_summary& d) {
  return {{"date", d.date},
          {"tz", d.tz},
          {"coverage_s", d.coverage_s},
          {"valid", d.valid},
          {"walking_s", d.walking_s},
          {"standing_s", d.standing_s},
          {"off_feet_s", d.off_feet_s},
          {"walking_bouts", d.walking_bouts},
          {"bouts_lt10s", d.bouts_lt10s},
          {"bouts_10_30s", d.bouts_10_30s},
          {"bouts_30_60s", d.bouts_30_60s},
          {"bouts_ge60s", d.bouts_ge60s},
          {"bout_median_s", d.bout_median_s},
          {"bout_p90_s", d.bout_p90_s},
          {"bout_longest_s", d.bout_longest_s},
          {"steps", d.steps},
          {"cadence_spm", d.cadence_spm},
          {"sit_to_stand", d.sit_to_stand},
          {"walking_min_by_hour", d.walking_min_by_hour}};
}

nlohmann::json activity_json(const core::activity_record& r) {
  nlohmann::json out = {{"episodes", nlohmann::json::array()}, {"gaps", nlohmann::json::array()},
                        {"days", nlohmann::json::array()}};
  for (const auto& e : r.episodes) out["episodes"].push_back(episode_json(e));
  for (const auto& g : r.gaps) out["gaps"].push_back(gap_json(g));
  for (const auto& d : r.days) out["days"].push_back(day_json(d));
  return out;
}

}  // namespace insoled::server
