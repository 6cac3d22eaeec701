#include "server/records/record_json.hpp"

#include <cmath>
#include <string>

#include "core/daily/civil_date.hpp"
#include "core/insole/sensor_layout.hpp"

namespace insoled::server::records {

namespace {

using nlohmann::json;

const json& member(const json& j, const char* where, const char* key) {
  if (!j.is_object()) throw record_error(std::string(where) + ": expected an object");
  const auto it = j.find(key);
  if (it == j.end()) throw record_error(std::string(where) + "." + key + ": missing");
  return *it;
}

double number(const json& j, const char* where, const char* key, double lo, double hi) {
  const auto& v = member(j, where, key);
  if (!v.is_number()) throw record_error(std::string(where) + "." + key + ": expected a number");
  const double x = v.get<double>();
  if (!std::isfinite(x) || x < lo || x > hi) throw record_error(std::string(where) + "." + key + ": out of range");
  return x;
}

long whole(const json& j, const char* where, const char* key, long hi) {
  const auto& v = member(j, where, key);
  if (!v.is_number_integer() && !v.is_number_unsigned())
    throw record_error(std::string(where) + "." + key + ": expected an integer");
  const auto x = v.get<std::int64_t>();
  if (x < 0 || x > hi) throw record_error(std::string(where) + "." + key + ": out of range");
  return static_cast<long>(x);
}

std::string text(const json& j, const char* where, const char* key, std::size_t max_chars) {
  const auto& v = member(j, where, key);
  if (!v.is_string()) throw record_error(std::string(where) + "." + key + ": expected a string");
  auto s = v.get<std::string>();
  if (s.size() > max_chars)
    throw record_error(std::string(where) + "." + key + ": longer than " + std::to_string(max_chars));
  return s;
}

bool flag(const json& j, const char* where, const char* key) {
  const auto& v = member(j, where, key);
  if (!v.is_boolean()) throw record_error(std::string(where) + "." + key + ": expected true or false");
  return v.get<bool>();
}

// "faulty_sensors": the names of core/insole/sensor_layout.hpp, each at most once, as a mask; a
// home from before sensor-fault detection sends none (0: all sound).
std::uint16_t faulty_sensors(const json& j, const char* where) {
  const auto it = j.find("faulty_sensors");
  if (it == j.end()) return 0;
  const std::string key = std::string(where) + ".faulty_sensors";
  if (!it->is_array() || it->size() > core::sensor_count) throw record_error(key + ": expected up to 10 sensor names");
  std::uint16_t mask = 0;
  for (const auto& name : *it) {
    if (!name.is_string()) throw record_error(key + ": expected sensor names");
    const auto& n = name.get_ref<const std::string&>();
    std::size_t k = 0;
    while (k < core::sensor_count && core::sensor_names[k] != n) ++k;
    if (k == core::sensor_count) throw record_error(key + ": not a sensor name");
    if (mask & (1u << k)) throw record_error(key + ": a sensor named twice");
    mask = static_cast<std::uint16_t>(mask | (1u << k));
  }
  return mask;
}

constexpr double max_t_s = 1e11;           // year 5138: beyond it a clock is wrong
constexpr double max_day_s = 25 * 3600.0;  // a local day with a DST hour
constexpr long max_count = 100000000;

}  // namespace

core::episode episode_from_json(const json& j) {
  const char* w = "episode";
  core::episode e;
  const auto state = text(j, w, "state", 16);
  if (state == "standing")
    e.st = core::state::standing;
  else if (state == "walking")
    e.st = core::state::walking;
  else if (state == "off_feet")
    e.st = core::state::off_feet;
  else
    throw record_error("episode.state: expected standing, walking or off_feet");
  e.start_t_s = number(j, w, "start_t_s", 0, max_t_s);
  e.end_t_s = number(j, w, "end_t_s", 0, max_t_s);
  if (e.end_t_s < e.start_t_s) throw record_error("episode.end_t_s: before start_t_s");
  e.steps = whole(j, w, "steps", max_count);
  e.classifier = text(j, w, "classifier", 32);
  e.mean_confidence = number(j, w, "mean_confidence", 0, 1);
  e.gap_s = number(j, w, "gap_s", 0, max_t_s);
  // The holes are inside the episode (1 ms: the resolution episodes are written at).
  if (e.gap_s > e.end_t_s - e.start_t_s + 0.001) throw record_error("episode.gap_s: longer than the episode");
  e.cut_short = flag(j, w, "cut_short");
  e.faulty_sensors = faulty_sensors(j, w);
  return e;
}

core::gap gap_from_json(const json& j) {
  core::gap g;
  g.start_t_s = number(j, "gap", "start_t_s", 0, max_t_s);
  g.end_t_s = number(j, "gap", "end_t_s", 0, max_t_s);
  if (g.end_t_s < g.start_t_s) throw record_error("gap.end_t_s: before start_t_s");
  return g;
}

core::daily_summary summary_from_json(const json& j) {
  const char* w = "summary";
  core::daily_summary d;
  d.date = text(j, w, "date", 10);
  if (!core::parse_civil_date(d.date)) throw record_error("summary.date: expected YYYY-MM-DD");
  d.tz = text(j, w, "tz", 64);
  d.coverage_s = number(j, w, "coverage_s", 0, max_day_s);
  d.valid = flag(j, w, "valid");
  d.walking_s = number(j, w, "walking_s", 0, max_day_s);
  d.standing_s = number(j, w, "standing_s", 0, max_day_s);
  d.off_feet_s = number(j, w, "off_feet_s", 0, max_day_s);
  d.walking_bouts = whole(j, w, "walking_bouts", max_count);
  d.bouts_lt10s = whole(j, w, "bouts_lt10s", max_count);
  d.bouts_10_30s = whole(j, w, "bouts_10_30s", max_count);
  d.bouts_30_60s = whole(j, w, "bouts_30_60s", max_count);
  d.bouts_ge60s = whole(j, w, "bouts_ge60s", max_count);
  d.bout_median_s = number(j, w, "bout_median_s", 0, max_day_s);
  d.bout_p90_s = number(j, w, "bout_p90_s", 0, max_day_s);
  d.bout_longest_s = number(j, w, "bout_longest_s", 0, max_day_s);
  d.steps = whole(j, w, "steps", max_count);
  d.cadence_spm = number(j, w, "cadence_spm", 0, 1e6);
  d.sit_to_stand = whole(j, w, "sit_to_stand", max_count);
  const auto& h = member(j, w, "walking_min_by_hour");
  if (!h.is_array() || h.size() != 24) throw record_error("summary.walking_min_by_hour: expected 24 numbers");
  for (std::size_t i = 0; i < 24; ++i) {
    if (!h[i].is_number() || !std::isfinite(h[i].get<double>()) || h[i].get<double>() < 0 || h[i].get<double>() > 120)
      throw record_error("summary.walking_min_by_hour[" + std::to_string(i) + "]: expected minutes 0..120");
    d.walking_min_by_hour[i] = h[i].get<double>();
  }
  return d;
}

}  // namespace insoled::server::records
