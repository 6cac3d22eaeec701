// `insoled simulate`: registers trials, day and stream and runs the one that was parsed.
#include "server/cli/simulate_command.hpp"

#include <memory>
#include <vector>

#include "server/cli/commands.hpp"

namespace insoled::server::cli {

void add_simulate_common_options(CLI::App& app, simulate_common& c) {
  app.add_option("--group", c.group, "Who is simulated")
      ->check(CLI::IsMember({"healthy", "patient"}))
      ->capture_default_str();
  app.add_option("--patient-type", c.patient_type,
                 "Kind of patient (--group patient only): hemiparetic (the paper's stroke survivors), "
                 "parkinsonian (like the real gaitpdb-ga patients) or mixed (trials: alternating; day: "
                 "hemiparetic; stream: ignored)")
      ->check(CLI::IsMember({"hemiparetic", "parkinsonian", "mixed"}))
      ->capture_default_str();
  app.add_option("--seed", c.seed, "Seed: the same seed gives the same samples")->capture_default_str();
  app.add_option("--insole", c.insole,
                 "Measurement model: clean (the paper's rig) or noisy (a consumer pressure insole)")
      ->check(CLI::IsMember({"clean", "noisy"}))
      ->capture_default_str();
  app.add_option("--initiation-dip", c.initiation_dip,
                 "An insole that reads low in the first strides of every walk: the 1 s mean force sum "
                 "dips to about this share of quiet standing (e.g. 0.4; 0 = off)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_flag(
      "--pd-turns", c.pd_turns,
      "Parkinsonian turning and freezing: turns of 6-10 quick shuffled steps with very short swings and "
      "a sliding foot, and freezing-like stepping in place (trials and day; stream: ignored; docs/simulator.md)");
}

void add_simulate_command(CLI::App& app, command_registry& out) {
  auto* sim = app.add_subcommand("simulate", "Simulated insole data: trials, a day at home, a live stream");
  sim->require_subcommand(1);
  auto runners = std::make_shared<std::vector<std::pair<CLI::App*, std::function<int()>>>>();
  runners->emplace_back(nullptr, add_simulate_trials(*sim));
  runners->back().first = sim->get_subcommands({}).back();
  runners->emplace_back(nullptr, add_simulate_day(*sim));
  runners->back().first = sim->get_subcommands({}).back();
  runners->emplace_back(nullptr, add_simulate_stream(*sim));
  runners->back().first = sim->get_subcommands({}).back();
  out.push_back({sim, [runners] {
                   for (auto& [sub, run] : *runners)
                     if (sub->parsed()) return run();
                   return exit_usage;
                 }});
}

}  // namespace insoled::server::cli
