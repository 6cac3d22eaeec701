// `insoled summarize REC.csv [--tz ZONE] [--start ISO-8601] [--json] [--method M] [--model FILE]
// [--group G] [--config FILE] [--set key=value ...]`: the daemon's pipeline (core::sample_pipeline:
// factors, classifier, off feet, then the episode builder) over a recording, and the episodes and
// daily summaries it makes. The cleaning rules (`episodes.*`) and the summaries' validity
// (`summaries.*`) come from the daemon's configuration, loaded and checked as by `insoled run`.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <vector>

#include "config/config_loader.hpp"
#include "config/daemon_config.hpp"
#include "core/classify/sample_pipeline.hpp"
#include "core/daily/activity_record.hpp"
#include "core/daily/wall_time.hpp"
#include "db/time_zone_file.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/recording_pipeline.hpp"
#include "server/cli/recording_stream.hpp"
#include "server/daemon/classifier_setup.hpp"
#include "server/records/activity_json.hpp"

namespace insoled::server::cli {

namespace {

struct summarize_options {
  std::string path;
  std::string tz;     // empty: the system's zone
  std::string start;  // empty: the header's `# start:`, else local midnight of today in tz
  bool json = false;
  pipeline_options pipeline;
};

// The machine's zone: $TZ, else the zoneinfo file /etc/localtime links to, else UTC.
std::string system_zone_name() {
  if (const char* tz = std::getenv("TZ"); tz && *tz) return tz[0] == ':' ? tz + 1 : tz;
  std::error_code ec;
  const auto target = std::filesystem::read_symlink("/etc/localtime", ec).string();
  const auto at = target.find("zoneinfo/");
  if (!ec && at != std::string::npos) return target.substr(at + 9);
  return "UTC";
}

// --tz, else the configuration's wearer.time_zone when a file or a --set names the configuration
// (the daemon's zone, UTC unless set), else the system's.
std::string zone_name_of(const summarize_options& o, const config::daemon_config& c) {
  if (!o.tz.empty()) return o.tz;
  const auto& sets = o.pipeline.sets;
  const bool zone_set =
      std::any_of(sets.begin(), sets.end(), [](const std::string& s) { return s.starts_with("wearer.time_zone="); });
  return !o.pipeline.config_file.empty() || zone_set ? c.wearer.time_zone : system_zone_name();
}

// The local time with its UTC offset, so that a repeated hour and a --start with an offset read
// unambiguously ("2026-10-25T02:30:00.00+01:00").
std::string local_time_text(double t_s, const core::time_zone& tz) { return core::format_wall_time(t_s, tz, 2); }

// Steps and cadence only for walking (a standing episode's heel strikes are weight shifts); the
// gaps of the record (time without samples) in their own table, those inside an episode in its
// notes too.
void print_text(const core::activity_record& r, const core::time_zone& tz) {
  std::printf("episodes (%zu, times in %s)\n", r.episodes.size(), tz.name().c_str());
  std::printf("%-28s %-9s %10s %6s %8s %6s %s\n", "start", "state", "duration_s", "steps", "cadence", "conf", "notes");
  for (const auto& e : r.episodes) {
    std::string notes = e.cut_short ? "cut short" : "";
    char gap[48];
    std::snprintf(gap, sizeof gap, "gap %.2f s", e.gap_s);
    if (e.gap_s > 0) notes += (notes.empty() ? "" : ", ") + std::string(gap);
    char steps[24] = "-", cadence[24] = "-";
    if (e.st == core::state::walking) {
      std::snprintf(steps, sizeof steps, "%ld", e.steps);
      std::snprintf(cadence, sizeof cadence, "%.1f", e.cadence_spm());
    }
    std::printf("%-28s %-9s %10.2f %6s %8s %6.3f %s\n", local_time_text(e.start_t_s, tz).c_str(),
                records::state_name(e.st), e.duration_s(), steps, cadence, e.mean_confidence, notes.c_str());
  }
  if (!r.gaps.empty()) {
    std::printf("\ngaps (%zu, no samples)\n%-28s %10s\n", r.gaps.size(), "start", "duration_s");
    for (const auto& g : r.gaps)
      std::printf("%-28s %10.2f\n", local_time_text(g.start_t_s, tz).c_str(), g.duration_s());
  }
  std::printf("\ndays\n%-10s %10s %5s %9s %10s %10s %6s %6s %10s %8s\n", "date", "coverage_s", "valid", "walking_s",
              "standing_s", "off_feet_s", "bouts", "steps", "cadence", "sit2st");
  for (const auto& d : r.days)
    std::printf("%-10s %10.0f %5s %9.0f %10.0f %10.0f %6ld %6ld %10.1f %8ld\n", d.date.c_str(), d.coverage_s,
                d.valid ? "yes" : "no", d.walking_s, d.standing_s, d.off_feet_s, d.walking_bouts, d.steps,
                d.cadence_spm, d.sit_to_stand);
}

int run_summarize(const summarize_options& o) {
  recording_stream rec(o.path, "the pipeline needs");
  const auto& h = rec.header();
  const config::daemon_config c = configuration_of(o.pipeline, h, rec.height_m());
  const core::time_zone tz = [&] {
    if (o.tz.empty()) return db::load_time_zone(zone_name_of(o, c));
    try {
      return db::load_time_zone(o.tz);
    } catch (const std::runtime_error& e) {
      throw usage_error("--tz: " + std::string(e.what()));
    }
  }();
  double start_t_s = 0;
  if (const auto given = start_of(o.start, h, tz)) {
    start_t_s = *given;
  } else {
    const double now_s = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    start_t_s = tz.day_start_t_s(tz.local_date(now_s));
  }
  const core::activity_record record = record_of(rec, c, start_t_s, tz);
  if (o.json)
    std::cout << records::activity_json(record).dump() << "\n";
  else
    print_text(record, tz);
  return std::cout ? exit_ok : exit_failure;
}

}  // namespace

void add_summarize_command(CLI::App& app, command_registry& out) {
  auto o = std::make_shared<summarize_options>();
  auto* sub = app.add_subcommand("summarize", "Episodes and daily summaries of a recording, by the daemon's pipeline");
  sub->add_option("recording", o->path, "Recording (PROTOCOL.md section 5)")->required()->check(CLI::ExistingFile);
  sub->add_option("--tz", o->tz,
                  "IANA time zone of the wearer (default: wearer.time_zone with --config, else the system's)");
  sub->add_option("--start", o->start,
                  "Wall-clock time of t_s = 0, ISO-8601, with Z or an offset, or local time in the zone (default: "
                  "the recording's '# start:', else midnight of today in the zone, so that the dates then change "
                  "from day to day). A local time that a change of offset skips is read with the offset before "
                  "it (02:30 on a spring-forward day in Berlin is 03:30 CEST); one that happens twice is the "
                  "first (02:30 on a fall-back day is 02:30+02:00)");
  sub->add_flag("--json", o->json, "One JSON object {\"episodes\": [...], \"gaps\": [...], \"days\": [...]}");
  add_pipeline_options(*sub, o->pipeline);
  sub->footer(
      "Columns: conf is the episode's mean classifier confidence (0-1); steps and cadence (steps/min) are "
      "shown for walking only; notes say 'cut short' when the end is not an observed change (a long gap, the "
      "end of the recording) and the seconds without samples inside. Days: coverage_s is the time with samples, "
      "valid whether it reaches summaries.valid_min_coverage_h (10 h by default), bouts the walking episodes, "
      "sit2st the rises from off feet to standing or walking. docs/episodes.md has the rules.");
  out.push_back({sub, [o] { return run_summarize(*o); }});
}

}  // namespace insoled::server::cli
