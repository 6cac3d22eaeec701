#pragma once
// The simulated insole as one object, for the daemon's default source: a wearer, a scenario, the
// insole's measurement and its serial link, built from a few settings. Pure (the caller paces it:
// one next_bytes() per 1/fs_hz of its clock) and endless.

#include <cstdint>
#include <memory>
#include <string>

#include "core/sim/sim_link.hpp"

namespace insoled::core {

enum class sim_scenario : std::uint8_t { day, trials };  // a day at home for ever | trials back to back

struct sim_source_params {
  sim_group group = sim_group::healthy;
  std::uint64_t seed = 1;
  bool noisy_insole = false;        // noisy_insole() instead of clean_insole()
  double initiation_dip_share = 0;  // measurement_params::initiation_dip_share (0 = off)
  sim_scenario scenario = sim_scenario::day;
  wire_format format = wire_format::binary;
  link_fault_spec faults{};  // parse_link_fault_spec("bluetooth", ...) for a realistic link
  double hours = 0;          // stop after this much simulated time; 0 = never
};

// Trials (stand, walk 5 m, stand) back to back, for ever.
std::unique_ptr<activity_source> make_endless_trials_source();

// Not thread-safe; one per stream.
class simulated_insole {
 public:
  explicit simulated_insole(const sim_source_params& p);

  bool done() const { return link_.done(); }
  // The bytes the insole sends for its next sample (may be empty: lost or silent).
  // REQUIRES: !done().
  const std::string& next_bytes() { return link_.next_bytes(); }
  // The sample just produced: counts, forces, true loads, reference state, steps.
  const sim_sample& sample() const { return link_.sample(); }
  // Its time on the simulation clock (s since start), for pacing.
  double sample_t_s() const { return link_.sample_t_s(); }
  double fs_hz() const { return sim_->fs_hz(); }
  const wearer& subject() const { return sim_->subject(); }

 private:
  std::unique_ptr<simulator> sim_;  // stable address for the link
  simulated_link link_;
};

}  // namespace insoled::core
