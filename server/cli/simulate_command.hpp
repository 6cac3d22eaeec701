#pragma once
// `insoled simulate trials|day|stream`: the pieces shared by the three subcommands.

#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

#include "core/sim/sim_measurement.hpp"
#include "core/sim/sim_wearer.hpp"
#include "server/cli/command_line.hpp"

namespace insoled::server::cli {

// Options every simulate subcommand takes.
struct simulate_common {
  std::string group = "healthy";  // healthy | patient
  std::uint64_t seed = 1;
  std::string insole = "clean";              // clean | noisy
  std::string patient_type = "hemiparetic";  // hemiparetic | parkinsonian | mixed (patients only)
  double initiation_dip = 0;                 // measurement_params::initiation_dip_share (0 = off)
  bool pd_turns = false;                     // wearer::shuffled_turns for every simulated wearer
  core::patient_type sim_patient_type() const {
    return patient_type == "parkinsonian" ? core::patient_type::parkinsonian
           : patient_type == "mixed"      ? core::patient_type::mixed
                                          : core::patient_type::hemiparetic;
  }
  core::sim_group sim_group() const { return group == "patient" ? core::sim_group::patient : core::sim_group::healthy; }
  core::measurement_params measurement() const {
    auto m = insole == "noisy" ? core::noisy_insole() : core::clean_insole();
    m.initiation_dip_share = initiation_dip;
    return m;
  }
};

void add_simulate_common_options(CLI::App& app, simulate_common& c);

// Each registers one subcommand of `simulate`; the runner returns the exit code.
std::function<int()> add_simulate_trials(CLI::App& simulate);
std::function<int()> add_simulate_day(CLI::App& simulate);
std::function<int()> add_simulate_stream(CLI::App& simulate);

}  // namespace insoled::server::cli
