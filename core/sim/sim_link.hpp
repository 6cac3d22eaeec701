#pragma once
// A simulated insole on its serial link: the simulator's samples as the bytes the insole would
// send (binary frames or text lines, PROTOCOL.md sections 2-3), with optional link faults. Pure:
// the caller paces it (sample i belongs to time sample_t_s()), so the daemon can read it as its
// default source and tests can read it as fast as they like.

#include <string>

#include "core/sim/sim_link_faults.hpp"
#include "core/sim/simulator.hpp"
#include "core/wire/raw_frame.hpp"

namespace insoled::core {

enum class wire_format { binary, text };

// Not thread-safe. `sim` must outlive the link.
class simulated_link {
 public:
  simulated_link(simulator& sim, wire_format format, const link_fault_spec& faults = {}, std::uint64_t seed = 1);

  bool done() const { return sim_->done(); }

  // Advances one sample and returns the bytes the link carries for it: one frame or line, maybe
  // preceded by garbage, maybe corrupted, or nothing (lost, silent). REQUIRES: !done().
  const std::string& next_bytes();

  // The last sample as the insole measured it (for tests and the dashboard's ground truth).
  const sim_sample& sample() const { return *last_; }
  // Time of the last sample on the simulation clock (s since start), for pacing.
  double sample_t_s() const { return last_ ? last_->t_s : 0; }
  // The frame of the last sample (seq and t_ms as sent).
  const raw_frame& frame() const { return frame_; }

 private:
  simulator* sim_;
  wire_format format_;
  link_faults faults_;
  const sim_sample* last_ = nullptr;
  raw_frame frame_{};
  std::string bytes_;
};

}  // namespace insoled::core
