#include "server/http/activity_export.hpp"

#include <charconv>
#include <cmath>

#include "core/signal/sensor_faults.hpp"
#include "server/http/time_text.hpp"
#include "server/records/activity_json.hpp"
#include "server/records/json_writer.hpp"

namespace insoled::server::http {

namespace {

using nlohmann::json;

// RFC 4180: quoted when it holds a comma, quote or line break.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string integer_text(long v) { return std::to_string(v); }

json quantity(double value, const char* unit, const char* code) {
  return {{"value", value}, {"unit", unit}, {"system", "http://unitsofmeasure.org"}, {"code", code}};
}

}  // namespace

std::string number_text(double v) {
  std::string out;
  records::append_number(out, v);
  return out;
}

std::string summaries_csv(const export_wearer& w, const std::vector<core::daily_summary>& days,
                          const std::string& today) {
  std::string out =
      "wearer_id,date,tz,partial,coverage_s,valid,walking_s,standing_s,off_feet_s,walking_bouts,bouts_lt10s,"
      "bouts_10_30s,bouts_30_60s,bouts_ge60s,bout_median_s,bout_p90_s,bout_longest_s,steps,cadence_spm,sit_to_stand";
  for (int h = 0; h < 24; ++h) out += (h < 10 ? ",walking_min_h0" : ",walking_min_h") + std::to_string(h);
  out += "\r\n";
  const std::string id = csv_field(w.id);
  for (const auto& d : days) {
    out += id + ',' + d.date + ',' + csv_field(d.tz) + ',' + (d.date == today ? "true" : "false") + ',' +
           number_text(d.coverage_s) + ',' + (d.valid ? "true" : "false") + ',' + number_text(d.walking_s) + ',' +
           number_text(d.standing_s) + ',' + number_text(d.off_feet_s) + ',' + integer_text(d.walking_bouts) + ',' +
           integer_text(d.bouts_lt10s) + ',' + integer_text(d.bouts_10_30s) + ',' + integer_text(d.bouts_30_60s) + ',' +
           integer_text(d.bouts_ge60s) + ',' + number_text(d.bout_median_s) + ',' + number_text(d.bout_p90_s) + ',' +
           number_text(d.bout_longest_s) + ',' + integer_text(d.steps) + ',' + number_text(d.cadence_spm) + ',' +
           integer_text(d.sit_to_stand);
    for (double m : d.walking_min_by_hour) out += ',' + number_text(m);
    out += "\r\n";
  }
  return out;
}

std::string summaries_json_text(const export_wearer& w, const std::vector<core::daily_summary>& days,
                                const std::string& today) {
  std::string out;
  out.reserve(128 + 480 * days.size());
  records::json_writer j(out);
  j.begin_object().key("days").begin_array();
  for (const auto& d : days) {
    const bool partial = d.date == today;
    records::write_day(j, d, &partial);
  }
  j.end_array();
  j.key("tz").value(w.tz->name());
  j.key("wearer_id").value(w.id);
  j.end_object();
  return out;
}

json summaries_json(const export_wearer& w, const std::vector<core::daily_summary>& days, const std::string& today) {
  return json::parse(summaries_json_text(w, days, today));
}

json summaries_fhir(const export_wearer& w, const std::vector<core::daily_summary>& days, const std::string& today,
                    double now_s) {
  const json subject = {{"identifier", {{"system", "urn:insoled:wearer"}, {"value", w.id}}}, {"display", w.name}};
  const json device = {{"identifier", {{"system", "urn:insoled:insole"}, {"value", w.id}}},
                       {"display", "insoled force-sensing insoles"}};
  const json category =
      json::array({{{"coding", json::array({{{"system", "http://terminology.hl7.org/CodeSystem/observation-category"},
                                             {"code", "activity"},
                                             {"display", "Activity"}}})}}});
  json entries = json::array();
  for (const auto& d : days) {
    const auto date = core::parse_civil_date(d.date);
    if (!date) continue;
    const json period = {{"start", iso_local(w.tz->day_start_t_s(*date), *w.tz)},
                         {"end", iso_local(w.tz->day_start_t_s(core::next_day(*date)), *w.tz)}};
    const bool partial = d.date == today;
    auto observation = [&](const std::string& kind, json code, json value) {
      json o = {{"resourceType", "Observation"},
                {"id", d.date + "-" + kind},
                {"status", partial ? "preliminary" : "final"},
                {"category", category},
                {"code", std::move(code)},
                {"subject", subject},
                {"device", device},
                {"effectivePeriod", period},
                {"valueQuantity", std::move(value)}};
      if (!d.valid)
        o["note"] = json::array({{{"text", "not a valid day: less wear time than the configured minimum"}}});
      entries.push_back({{"fullUrl", "urn:insoled:" + w.id + ":" + d.date + ":" + kind}, {"resource", std::move(o)}});
    };
    auto own = [&](const char* code, const char* display) {
      return json{{"coding", json::array({{{"system", fhir_code_system}, {"code", code}, {"display", display}}})},
                  {"text", display}};
    };
    observation("steps",
                {{"coding", json::array({{{"system", "http://loinc.org"},
                                          {"code", "41950-7"},
                                          {"display", "Number of steps in 24 hour Measured"}}})},
                 {"text", "Steps per day"}},
                quantity(static_cast<double>(d.steps), "/d", "/d"));
    observation("walking-minutes", own("walking-minutes", "Walking time per day"),
                quantity(d.walking_s / 60, "min", "min"));
    observation("standing-minutes", own("standing-minutes", "Standing time per day"),
                quantity(d.standing_s / 60, "min", "min"));
    observation("off-feet-minutes", own("off-feet-minutes", "Off-feet time (worn, no load) per day"),
                quantity(d.off_feet_s / 60, "min", "min"));
    observation("walking-bouts", own("walking-bouts", "Walking bouts per day"),
                quantity(static_cast<double>(d.walking_bouts), "/d", "/d"));
  }
  return {{"resourceType", "Bundle"},
          {"type", "collection"},
          {"timestamp", iso_local(now_s, *w.tz)},
          {"entry", std::move(entries)}};
}

json episode_entry_json(const export_wearer& w, const listed_episode& e) {
  auto j = records::episode_json(e.episode);
  j["start"] = iso_local(e.episode.start_t_s, *w.tz);
  j["end"] = iso_local(e.episode.end_t_s, *w.tz);
  j["in_progress"] = e.in_progress;
  return j;
}

std::string episodes_csv(const export_wearer& w, const std::vector<listed_episode>& episodes) {
  std::string out =
      "wearer_id,tz,state,start,end,start_t_s,end_t_s,duration_s,steps,cadence_spm,classifier,mean_confidence,"
      "gap_s,cut_short,in_progress,data_quality,faulty_sensors\r\n";
  const std::string id = csv_field(w.id), tz = csv_field(w.tz->name());
  for (const auto& le : episodes) {
    const auto& e = le.episode;
    out += id + ',' + tz + ',' + records::state_name(e.st) + ',' + iso_local(e.start_t_s, *w.tz) + ',' +
           iso_local(e.end_t_s, *w.tz) + ',' + number_text(e.start_t_s) + ',' + number_text(e.end_t_s) + ',' +
           number_text(e.duration_s()) + ',' + integer_text(e.steps) + ',' + number_text(e.cadence_spm()) + ',' +
           csv_field(e.classifier) + ',' + number_text(e.mean_confidence) + ',' + number_text(e.gap_s) + ',' +
           (e.cut_short ? "true" : "false") + ',' + (le.in_progress ? "true" : "false") + ',' +
           records::data_quality_name(e.faulty_sensors) + ',' + core::faulty_names(e.faulty_sensors, ";") + "\r\n";
  }
  return out;
}

json gap_entry_json(const export_wearer& w, const core::gap& g) {
  auto j = records::gap_json(g);
  j["start"] = iso_local(g.start_t_s, *w.tz);
  j["end"] = iso_local(g.end_t_s, *w.tz);
  return j;
}

}  // namespace insoled::server::http
