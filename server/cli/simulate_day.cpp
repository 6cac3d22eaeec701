// `insoled simulate day`: hours at home as one recording, with the ground-truth episodes.
#include <cmath>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "core/recording/recording_writer.hpp"
#include "core/sim/sim_day.hpp"
#include "core/sim/sim_episodes.hpp"
#include "server/cli/simulate_command.hpp"

namespace insoled::server::cli {

namespace {

struct day_options {
  simulate_common common;
  double hours = 24;
  std::string out_path;
  std::string episodes_path;
};

void write_episode(std::ostream& out, const core::sim_episode& e) {
  out << e.start_s << ',' << e.end_s << ',' << static_cast<int>(e.state) << ',' << core::to_string(e.activity) << ','
      << e.steps << '\n';
}

int run_day(const day_options& o) {
  core::seeded_rng rng(o.common.seed);
  const auto kind = o.common.sim_patient_type();
  const bool pd = o.common.group == "patient" && kind == core::patient_type::parkinsonian;
  auto w =
      core::make_wearer(o.common.sim_group(), o.common.group == "patient" ? (pd ? "D01" : "P01") : "H01", rng, kind);
  w.shuffled_turns = o.common.pd_turns;
  const auto limit = static_cast<std::uint64_t>(std::llround(o.hours * 3600 * 100));
  core::simulator sim(w, core::make_day_source(w), o.common.measurement(), o.common.seed, 100, limit);

  std::ofstream rec_file(o.out_path, std::ios::binary);
  if (!rec_file) throw std::runtime_error("cannot write " + o.out_path);
  std::ofstream ep_file;
  if (!o.episodes_path.empty()) {
    ep_file.open(o.episodes_path, std::ios::binary);
    if (!ep_file) throw std::runtime_error("cannot write " + o.episodes_path);
    ep_file << "# insole-episodes: 1\n# subject: " << sim.subject().subject << "\nstart_s,end_s,state,activity,steps\n";
  }
  core::recording_writer writer(rec_file);
  auto h = sim.header();
  h.extra["hours"] = std::to_string(o.hours);
  writer.write_header(h);
  core::episode_tracker episodes(sim.fs_hz());
  std::uint64_t n = 0;
  while (!sim.done()) {
    const auto& s = sim.next();
    writer.write(core::to_recorded(s));
    if (auto e = episodes.push(s); e && ep_file.is_open()) write_episode(ep_file, *e);
    ++n;
  }
  if (auto e = episodes.finish(); e && ep_file.is_open()) write_episode(ep_file, *e);
  writer.flush();
  if (!rec_file) throw std::runtime_error("write failed: " + o.out_path);
  if (ep_file.is_open() && !ep_file.flush()) throw std::runtime_error("write failed: " + o.episodes_path);
  std::cout << "wrote " << n << " samples to " << o.out_path << "\n";
  return exit_ok;
}

}  // namespace

std::function<int()> add_simulate_day(CLI::App& simulate) {
  auto o = std::make_shared<day_options>();
  auto* app = simulate.add_subcommand("day", "A day at home: off feet, standing spells, walking bouts");
  add_simulate_common_options(*app, o->common);
  app->add_option("--hours", o->hours, "Length of the recording in hours")
      ->check(CLI::Range(0.001, 24.0 * 14))
      ->capture_default_str();
  app->add_option("--out", o->out_path, "The recording (CSV, PROTOCOL.md section 5)")->required();
  app->add_option("--episodes", o->episodes_path, "Ground-truth episodes: start_s,end_s,state,activity,steps");
  return [o] { return run_day(*o); };
}

}  // namespace insoled::server::cli
