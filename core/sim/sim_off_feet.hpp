#pragma once
// Off feet (PROTOCOL.md section 6, state 2): sitting with the feet resting on the floor (a small
// residual load, mostly on the heels, fidgeting), lying or insoles not worn (next to nothing).

#include "core/base/seeded_rng.hpp"
#include "core/sim/sim_activity.hpp"
#include "core/sim/sim_wearer.hpp"

namespace insoled::core {

// Not thread-safe.
class off_feet_model {
 public:
  off_feet_model(const wearer& w, seeded_rng rng);

  // Starts a new off-feet spell of the given kind (sit, lie or not_worn): draws its loads.
  void start(activity_kind kind);

  // Advances by dt_s and returns the ten site loads (N) of the current spell.
  force_array step(double dt_s);

  // The loads a sitting wearer puts on the insoles, as the start and end of standing up and
  // sitting down: the current spell's when sitting, else a fresh sitting posture.
  force_array sitting_loads() const;

 private:
  const wearer* w_;
  seeded_rng rng_;
  activity_kind kind_ = activity_kind::sit;
  std::array<double, 2> foot_n_{};  // mean per-foot load of the spell
  std::array<double, 2> drift_{};   // slow multiplicative fluctuation per foot
  force_array offset_n_{};          // lying / not worn: tiny static loads (insole bent in the shoe)
};

}  // namespace insoled::core
