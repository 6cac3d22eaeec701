#include "config/report_json.hpp"

#include <cassert>

#include "config/json_fields.hpp"
#include "config/summary_json.hpp"

namespace insoled::config {

namespace detail {

namespace {

nlohmann::json delay_json(const core::delay_summary& d) {
  return {{"mean", number_json(d.count ? d.mean_ms : std::nan(""))},
          {"sd", number_json(d.count ? d.sd_ms : std::nan(""))},
          {"count", d.count}};
}

core::delay_summary delay_from(const nlohmann::json& j, const std::string& where) {
  core::delay_summary d;
  d.count = count(field(j, where, "count"), path_of(where, "count"));
  d.mean_ms = number_or_nan(field(j, where, "mean"), path_of(where, "mean"));
  d.sd_ms = number_or_nan(field(j, where, "sd"), path_of(where, "sd"));
  return d;
}

}  // namespace

nlohmann::json summary_json(const core::evaluation_summary& s) {
  return {{"standing", number_json(s.standing)},
          {"walking", number_json(s.walking)},
          {"mean", number_json(s.mean)},
          {"off_feet", number_json(s.off_feet)},
          {"delay_start_ms", delay_json(s.delay_start_ms)},
          {"delay_stop_ms", delay_json(s.delay_stop_ms)},
          {"missed", s.missed()},
          {"missed_start", s.missed_start},
          {"missed_stop", s.missed_stop},
          {"standing_samples", s.standing_samples},
          {"walking_samples", s.walking_samples},
          {"off_feet_samples", s.off_feet_samples},
          {"samples", s.samples},
          {"recordings", s.recordings}};
}

core::evaluation_summary summary_from_json(const nlohmann::json& j, const std::string& w) {
  core::evaluation_summary s;
  s.standing = number_or_nan(field(j, w, "standing"), path_of(w, "standing"));
  s.walking = number_or_nan(field(j, w, "walking"), path_of(w, "walking"));
  s.mean = number_or_nan(field(j, w, "mean"), path_of(w, "mean"));
  s.off_feet = number_or_nan(field(j, w, "off_feet"), path_of(w, "off_feet"));
  s.delay_start_ms = delay_from(field(j, w, "delay_start_ms"), path_of(w, "delay_start_ms"));
  s.delay_stop_ms = delay_from(field(j, w, "delay_stop_ms"), path_of(w, "delay_stop_ms"));
  s.missed_start = count(field(j, w, "missed_start"), path_of(w, "missed_start"));
  s.missed_stop = count(field(j, w, "missed_stop"), path_of(w, "missed_stop"));
  s.standing_samples = count(field(j, w, "standing_samples"), path_of(w, "standing_samples"));
  s.walking_samples = count(field(j, w, "walking_samples"), path_of(w, "walking_samples"));
  s.off_feet_samples = count(field(j, w, "off_feet_samples"), path_of(w, "off_feet_samples"));
  s.samples = count(field(j, w, "samples"), path_of(w, "samples"));
  s.recordings = count(field(j, w, "recordings"), path_of(w, "recordings"));
  return s;
}

}  // namespace detail

std::string evaluation_json(const std::vector<method_result>& methods) {
  assert(!methods.empty());
  nlohmann::json out;
  out["methods"] = nlohmann::json::object();
  for (const auto& m : methods) {
    auto j = detail::summary_json(m.result);
    j.erase("samples");
    j.erase("recordings");
    j["filtered"] = m.filtered;
    out["methods"][m.method] = j;
  }
  out["samples"] = methods.front().result.samples;
  out["recordings"] = methods.front().result.recordings;
  return out.dump();
}

}  // namespace insoled::config
