// `insoled summaries|episodes [--from X] [--to Y] [--format csv|json] [--config FILE] [--set k=v]`:
// the REST export's CSV and JSON (server/http/activity_export.hpp) over the database that
// `insoled run` writes, read-only, to stdout: a stored record read without sqlite3.
#include "server/cli/export_command.hpp"

#include <iostream>
#include <memory>
#include <optional>

#include "config/config_error.hpp"
#include "config/config_loader.hpp"
#include "db/store_reader.hpp"
#include "db/time_zone_file.hpp"
#include "server/base/host_clock.hpp"
#include "server/cli/commands.hpp"
#include "server/http/activity_export.hpp"
#include "server/http/episode_listing.hpp"
#include "server/http/time_text.hpp"

namespace insoled::server::cli {

namespace {

struct export_options {
  std::string config_file;
  std::vector<std::string> sets;
  std::string from, to;
  std::string format = "csv";
};

void add_common(CLI::App* sub, const std::shared_ptr<export_options>& o, const char* from_help, const char* to_help) {
  sub->add_option("--config", o->config_file, "Configuration file (the database and wearer, as for `insoled run`)")
      ->check(CLI::ExistingFile);
  sub->add_option("--set", o->sets, "Override one key, e.g. --set storage.database=/var/lib/insoled/insoled.db")
      ->type_name("KEY=VALUE");
  sub->add_option("--from", o->from, from_help);
  sub->add_option("--to", o->to, to_help);
  sub->add_option("--format", o->format, "csv (default) or json")->check(CLI::IsMember({"csv", "json"}));
}

// The loaded configuration, or nothing after printing why.
std::optional<config::daemon_config> load(const export_options& o) {
  try {
    auto c = config::load_config(o.config_file.empty() ? std::nullopt : std::optional(o.config_file), o.sets);
    if (c.storage.database.empty()) throw config::config_error("config: storage.database is empty: nothing to export");
    return c;
  } catch (const config::config_error& e) {
    std::cerr << e.what() << "\n";
    return std::nullopt;
  }
}

int run_summaries(const export_options& o) {
  const auto c = load(o);
  if (!c) return exit_failure;
  const auto tz = db::load_time_zone(c->wearer.time_zone);
  const double now_s = host_now_s();
  const auto today = tz.local_date(now_s);
  const auto last = o.to.empty() ? std::optional(today) : core::parse_civil_date(o.to);
  const auto first = o.from.empty() ? std::optional(core::civil_from_days(core::days_from_civil(*last) - 29))
                                    : core::parse_civil_date(o.from);
  if (!first || !last) {
    std::cerr << "insoled summaries: --from and --to take a date YYYY-MM-DD\n";
    return exit_usage;
  }
  db::store_reader reader(c->storage.database);
  const http::export_wearer w{c->wearer.id.empty() ? reader.wearer_id().value_or("") : c->wearer.id, c->wearer.name,
                              &tz};
  const auto days = reader.summaries(*first, *last);
  if (o.format == "json")
    std::cout << http::summaries_json(w, days, core::to_string(today)).dump(2) << "\n";
  else
    std::cout << http::summaries_csv(w, days, core::to_string(today));
  return exit_ok;
}

int run_episodes(const export_options& o) {
  const auto c = load(o);
  if (!c) return exit_failure;
  const auto tz = db::load_time_zone(c->wearer.time_zone);
  const double now_s = host_now_s();
  db::episode_page_query q;
  const auto to = o.to.empty() ? std::optional(now_s + 1) : http::parse_instant(o.to, tz, true);
  const auto from = o.from.empty() ? std::optional(*to - 86400) : http::parse_instant(o.from, tz);
  if (!from || !to) {
    std::cerr << "insoled episodes: --from and --to take ISO-8601 with an offset or a date YYYY-MM-DD\n";
    return exit_usage;
  }
  q.from_t_s = *from;
  q.to_t_s = *to;
  db::store_reader reader(c->storage.database);
  const http::export_wearer w{c->wearer.id.empty() ? reader.wearer_id().value_or("") : c->wearer.id, c->wearer.name,
                              &tz};
  std::vector<http::listed_episode> all;
  for (;;) {  // pages of 1000, newest first, as the API gives them
    auto page = http::list_episodes(reader, q, 1000);
    for (auto& e : page.episodes) all.push_back(std::move(e));
    if (!page.more) break;
    q.before_start_t_s = all.back().episode.start_t_s;
  }
  if (o.format == "json") {
    auto list = nlohmann::json::array();
    for (const auto& e : all) list.push_back(http::episode_entry_json(w, e));
    std::cout << nlohmann::json{{"wearer_id", w.id}, {"tz", tz.name()}, {"episodes", std::move(list)}}.dump(2) << "\n";
  } else {
    std::cout << http::episodes_csv(w, all);
  }
  return exit_ok;
}

}  // namespace

void add_export_commands(CLI::App& app, std::vector<command>& out) {
  auto s = std::make_shared<export_options>();
  auto* summaries = app.add_subcommand("summaries", "Export the stored daily summaries (CSV or JSON, as the REST API)");
  add_common(summaries, s, "First day YYYY-MM-DD (default: 29 days before --to)",
             "Last day YYYY-MM-DD (default: today)");
  out.push_back({summaries, [s] { return run_summaries(*s); }});

  auto e = std::make_shared<export_options>();
  auto* episodes =
      app.add_subcommand("episodes", "Export the stored episodes, newest first (CSV or JSON, as the REST API)");
  add_common(episodes, e, "From: ISO-8601 with an offset, or a date in the wearer's zone (default: 24 h before --to)",
             "To: the same; a date includes that whole day (default: now)");
  out.push_back({episodes, [e] { return run_episodes(*e); }});
}

}  // namespace insoled::server::cli
