#include "server/cli/recording_pipeline.hpp"

#include <stdexcept>

#include "config/config_error.hpp"
#include "config/config_loader.hpp"
#include "core/classify/sample_pipeline.hpp"
#include "core/daily/wall_time.hpp"
#include "core/insole/sensor_layout.hpp"
#include "server/cli/method_option.hpp"
#include "server/daemon/classifier_setup.hpp"

namespace insoled::server::cli {

void add_pipeline_options(CLI::App& sub, pipeline_options& o) {
  o.method_flag = add_method_option(sub, o.method, "Classifier (default: classifier.method, ann)");
  sub.add_option("--model", o.model, "Model file (default: models/<group>.json)")->check(CLI::ExistingFile);
  sub.add_option("--group", o.group, "Wearer group for the default model (default: the recording's)")
      ->check(CLI::IsMember({"healthy", "patient"}));
  sub.add_option("--config", o.config_file,
                 "Daemon configuration (config/insoled.example.json): episodes.*, summaries.*, classifier.*, "
                 "wearer.group and wearer.time_zone are used")
      ->check(CLI::ExistingFile);
  sub.add_option("--set", o.sets, "Override one configuration key, e.g. --set episodes.merge_gap_s=5 (repeatable)")
      ->type_name("KEY=VALUE");
}

config::daemon_config configuration_of(const pipeline_options& o, const core::recording_header& h, double height_m) {
  const auto file = o.config_file.empty() ? std::nullopt : std::optional(o.config_file);
  config::daemon_config c = config::load_config(file);  // a bad file: a failure (exit 1)
  try {
    c = config::load_config(file, o.sets);
  } catch (const config::config_error& e) {
    throw usage_error(e.what());  // a bad --set: a usage error
  }
  c.wearer.height_m = height_m;
  if (!o.group.empty())
    c.wearer.group = o.group;
  else if (!h.group.empty())
    c.wearer.group = h.group;
  if (o.method_flag && o.method_flag->count() > 0) c.classifier.method = o.method;
  if (!o.model.empty()) c.classifier.model = o.model;
  return c;
}

std::optional<double> start_of(const std::string& start_text, const core::recording_header& h,
                               const core::time_zone& tz) {
  if (start_text.empty()) {
    if (h.start.empty()) return std::nullopt;
    const auto t = core::parse_instant(h.start);
    if (!t)
      throw std::runtime_error(
          "# start: expected an ISO-8601 time with Z or an offset such as 2026-12-16T08:00:00Z, got \"" + h.start +
          "\"");
    return t;
  }
  const auto w = core::parse_wall_time(start_text);
  if (!w)
    throw usage_error(
        "--start: expected an ISO-8601 date or time such as 2026-03-29 or "
        "2026-03-29T08:00:00+02:00, got \"" +
        start_text + "\"");
  return core::to_utc_s(*w, tz);
}

core::activity_record record_of(recording_stream& rec, const config::daemon_config& c, double start_t_s,
                                const core::time_zone& tz) {
  auto cls = make_configured_classifier(c);
  core::sample_pipeline pipeline(core::calibration{}, core::make_sensor_geometry(rec.height_m()), rec.header().fs_hz,
                                 cls.factors, std::move(cls.classifier), cls.steps, cls.bridge);
  core::record_builder builder(c.episodes, std::string(pipeline.method()));
  const auto build = [&builder](std::span<const core::pipeline_sample> released) {
    for (const auto& p : released) builder.push(p.sample);
  };
  core::recorded_sample s;
  bool gap = false;
  while (rec.next(s, gap)) build(pipeline.push_forces(s.force_n, start_t_s + s.t_s, gap));
  build(pipeline.finish());
  return builder.finish(tz, c.summaries);
}

}  // namespace insoled::server::cli
