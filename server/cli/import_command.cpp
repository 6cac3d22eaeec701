// `insoled import REC.csv [--start ISO-8601] [--method M] [--model FILE] [--group G] [--config FILE]
// [--set key=value ...]`: a recording (a memory-card upload, a day from the lab, a demo's history)
// through the daemon's pipeline as fast as it runs (the code of `insoled summarize`,
// recording_pipeline.hpp) and straight into the daemon's database (storage.database), sample k at
// start + t_s, the days summarized in wearer.time_zone. One transaction: all or nothing.
//
// Time already stored is never stored twice: when a stored episode overlaps the recording's span
// the import is refused with one line naming the span, and nothing is written (docs/episodes.md).
#include <iostream>
#include <stdexcept>
#include <vector>

#include "core/daily/wall_time.hpp"
#include "db/episode_store.hpp"
#include "db/time_zone_file.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/recording_pipeline.hpp"
#include "server/cli/recording_stream.hpp"

namespace insoled::server::cli {

namespace {

struct import_options {
  std::string path;
  std::string start;  // empty: the header's `# start:`
  pipeline_options pipeline;
};

int run_import(const import_options& o) {
  recording_stream rec(o.path, "the pipeline needs");
  const auto& h = rec.header();
  const config::daemon_config c = configuration_of(o.pipeline, h, rec.height_m());
  if (c.storage.database.empty()) throw std::runtime_error("storage.database is empty: nowhere to import to");
  const core::time_zone tz = db::load_time_zone(c.wearer.time_zone);
  const auto start_t_s = start_of(o.start, h, tz);
  if (!start_t_s)
    throw std::runtime_error(o.path +
                             " has no '# start:' line saying when it was recorded: give --start, "
                             "e.g. --start 2026-12-16T08:00:00+01:00");
  const core::activity_record record = record_of(rec, c, *start_t_s, tz);
  if (record.episodes.empty()) throw std::runtime_error(o.path + ": no samples, nothing to import");

  db::store_options store_opts;
  store_opts.recover_in_progress = false;  // the daemon may be running: its open episode is its own
  db::episode_store store(c.storage.database, store_opts);
  const double first_s = record.episodes.front().start_t_s, last_s = record.episodes.back().end_t_s;
  const auto first_text = core::format_wall_time(first_s, tz, 2), last_text = core::format_wall_time(last_s, tz, 2);
  const auto span = first_text + " to " + last_text;
  if (store.covered(first_s, last_s))
    throw std::runtime_error(c.storage.database + " already holds episodes between " + first_text + " and " +
                             last_text + " (imported before?): nothing imported");
  std::vector<db::store_item> items;
  for (const auto& e : record.episodes) items.emplace_back(e);
  for (const auto& g : record.gaps) items.emplace_back(g);
  store.write(items);
  const auto days = store.recompute_summaries(tz, tz.local_date(first_s), tz.local_date(last_s), c.summaries);
  std::cout << "imported " << o.path << " into " << c.storage.database << ": " << record.episodes.size()
            << " episodes and " << record.gaps.size() << " gaps, " << span << ", " << days.size() << " day"
            << (days.size() == 1 ? "" : "s") << " summarized in " << tz.name() << "\n";
  return std::cout ? exit_ok : exit_failure;
}

}  // namespace

void add_import_command(CLI::App& app, command_registry& out) {
  auto o = std::make_shared<import_options>();
  auto* sub = app.add_subcommand(
      "import", "Store a recording's episodes and daily summaries in the daemon's database, as fast as it runs");
  sub->add_option("recording", o->path, "Recording (PROTOCOL.md section 5)")->required()->check(CLI::ExistingFile);
  sub->add_option("--start", o->start,
                  "Wall-clock time of t_s = 0, ISO-8601; without an offset, local time in wearer.time_zone "
                  "(default: the recording's '# start:' line)");
  add_pipeline_options(*sub, o->pipeline);
  sub->footer(
      "The database is storage.database (default insoled.db; --set storage.database=FILE). A recording "
      "whose time is already stored is refused, and nothing is written.");
  out.push_back({sub, [o] { return run_import(*o); }});
}

}  // namespace insoled::server::cli
