#pragma once
// The exports of a wearer's record, shared by the REST API (/summaries/daily, /episodes) and the
// command line (`insoled summaries|episodes`): CSV with a header row, JSON, and (summaries) an
// HL7 FHIR R4 Bundle. Field names are those of core/daily_summary.hpp and core/episode.hpp;
// docs/api.md documents every column and the FHIR code system.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/daily/daily_summary.hpp"
#include "core/daily/episode.hpp"
#include "core/daily/time_zone.hpp"

namespace insoled::server::http {

struct export_wearer {
  std::string id;
  std::string name;
  const core::time_zone* tz = nullptr;  // must outlive the call
};

// An episode as listed: closed, or the one in progress (its end is the last checkpoint).
struct listed_episode {
  core::episode episode;
  bool in_progress = false;
};

// The FHIR code system of the project's own codes (walking-minutes, ...), documented in docs/api.md.
inline constexpr const char* fhir_code_system = "https://github.com/insoled/insoled/fhir/CodeSystem/activity";

// `today`: the wearer's local date now; that day is marked partial.
std::string summaries_csv(const export_wearer& w, const std::vector<core::daily_summary>& days,
                          const std::string& today);
// {"days": [...], "tz", "wearer_id"}, written as text (the hot path of GET /summaries/daily);
// summaries_json is the same read back.
std::string summaries_json_text(const export_wearer& w, const std::vector<core::daily_summary>& days,
                                const std::string& today);
nlohmann::json summaries_json(const export_wearer& w, const std::vector<core::daily_summary>& days,
                              const std::string& today);
// A Bundle of type collection: per day, Observations of steps (LOINC 41950-7), walking, standing
// and off-feet minutes and walking bouts (fhir_code_system), effectivePeriod the local day.
nlohmann::json summaries_fhir(const export_wearer& w, const std::vector<core::daily_summary>& days,
                              const std::string& today, double now_s);

nlohmann::json episode_entry_json(const export_wearer& w, const listed_episode& e);
std::string episodes_csv(const export_wearer& w, const std::vector<listed_episode>& episodes);
nlohmann::json gap_entry_json(const export_wearer& w, const core::gap& g);

// The shortest text that reads back as v (std::to_chars).
std::string number_text(double v);

}  // namespace insoled::server::http
