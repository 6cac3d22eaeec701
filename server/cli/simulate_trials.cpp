// `insoled simulate trials`: a cohort of the paper's trials (section 2.3), one recording each.
#include <filesystem>
#include <iostream>

#include "core/recording/recording_writer.hpp"
#include "core/sim/sim_trial.hpp"
#include "server/cli/simulate_command.hpp"

namespace insoled::server::cli {

namespace {

struct trials_options {
  simulate_common common;
  int subjects = 10;
  int trials = 10;
  core::trial_params trial;
  std::string out_dir;
};

int run_trials(const trials_options& o) {
  std::filesystem::create_directories(o.out_dir);
  auto cohort = core::make_cohort(o.common.sim_group(), o.subjects, o.common.seed, o.common.sim_patient_type());
  for (auto& w : cohort) w.shuffled_turns = o.common.pd_turns;
  const auto m = o.common.measurement();
  std::size_t samples = 0;
  for (const auto& w : cohort) {
    for (int k = 1; k <= o.trials; ++k) {
      const auto rec = core::simulate_trial(w, k, o.common.seed, m, o.trial);
      const auto path = std::filesystem::path(o.out_dir) / (rec.name + ".csv");
      core::write_recording(path.string(), rec);
      samples += rec.samples.size();
    }
  }
  std::cout << "wrote " << cohort.size() * static_cast<std::size_t>(o.trials) << " trials (" << samples
            << " samples) to " << o.out_dir << "\n";
  return exit_ok;
}

}  // namespace

std::function<int()> add_simulate_trials(CLI::App& simulate) {
  auto o = std::make_shared<trials_options>();
  auto* app = simulate.add_subcommand(
      "trials", "The paper's trials: stand, walk 5 m, stop, stand; writes DIR/<subject>_T<k>.csv");
  add_simulate_common_options(*app, o->common);
  app->add_option("--subjects", o->subjects, "Wearers in the cohort")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app->add_option("--trials", o->trials, "Trials per wearer")->check(CLI::Range(1, 1000))->capture_default_str();
  app->add_option("--distance-m", o->trial.distance_m, "Length of the walk (the paper's 5 m)")
      ->check(CLI::Range(0.5, 10000.0))
      ->capture_default_str();
  app->add_option("--turn-every-m", o->trial.turn_every_m,
                  "A turn after every so many metres of the walk (0 = straight, as in the paper)")
      ->check(CLI::Range(0.0, 10000.0))
      ->capture_default_str();
  app->add_option("--out", o->out_dir, "Directory for the recordings (created)")->required();
  return [o] { return run_trials(*o); };
}

}  // namespace insoled::server::cli
