#pragma once
// The daemon's pipeline over a recording, as fast as it runs: core::sample_pipeline (factors,
// classifier, off feet) then the episode builder, with the daemon's configuration. One piece of
// code for `insoled summarize` (which prints the record) and `insoled import` (which stores it);
// a replay (`insoled run` with source.kind=replay) runs the same pipeline and builder on the link.

#include <optional>
#include <string>
#include <vector>

#include "config/daemon_config.hpp"
#include "core/classify/method.hpp"
#include "core/daily/activity_record.hpp"
#include "core/daily/time_zone.hpp"
#include "core/recording/recording.hpp"
#include "server/cli/command_line.hpp"
#include "server/cli/recording_stream.hpp"

namespace insoled::server::cli {

// The options both commands take to choose the configuration and the classifier.
struct pipeline_options {
  core::classifier_method method = core::classifier_method::ann;
  std::string model;                         // empty: the default model of the group
  std::string group;                         // empty: the recording's group, else the configuration's
  std::string config_file;                   // empty: the defaults
  std::vector<std::string> sets;             // "key=value", as `insoled run --set`
  const CLI::Option* method_flag = nullptr;  // given on the line: overrides classifier.method
};

// Adds --method, --model, --group, --config and --set to `sub`. `o` must outlive the parse.
void add_pipeline_options(CLI::App& sub, pipeline_options& o);

// The daemon's configuration as the options give it; flags given on the line win. Throws
// config::config_error (one line) for a bad file, usage_error for a bad --set.
config::daemon_config configuration_of(const pipeline_options& o, const core::recording_header& h, double height_m);

// The instant of the recording's t_s = 0: `start_text` (ISO-8601; without an offset, local time
// in `tz`), else the header's `# start:`; nullopt when neither gives one. Throws usage_error
// (one line) for a `start_text` that is not a time.
std::optional<double> start_of(const std::string& start_text, const core::recording_header& h,
                               const core::time_zone& tz);

// Runs the rest of `rec` through the pipeline, sample k at start_t_s + t_s, and returns its
// record with the days summarized in `tz`. Throws std::runtime_error (FILE:LINE:COLUMN: ...) on a
// malformed row.
core::activity_record record_of(recording_stream& rec, const config::daemon_config& c, double start_t_s,
                                const core::time_zone& tz);

}  // namespace insoled::server::cli
