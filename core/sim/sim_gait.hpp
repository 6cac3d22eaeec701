#pragma once
// Per-site loads of both feet through one walking bout: APA, heel-to-toe roll-over in stance,
// unloaded or dragged swing, and the blend back into quiet standing at the end.

#include "core/sim/sim_standing.hpp"
#include "core/sim/sim_walk_plan.hpp"

namespace insoled::core {

// Not thread-safe. Times are seconds from the start of the bout and must not decrease.
class gait_model {
 public:
  gait_model(const wearer& w, walk_plan plan);

  // The quiet-standing pose as changed by the anticipatory postural adjustment: the COP first
  // moves toward the swing foot's heel, then the load moves onto the stance foot (paper
  // section 4, Dipaola 2017).
  standing_pose apa_pose(standing_pose quiet, double t_s) const;

  // Loads (N, sites toe..heel) of foot f at t_s (real seconds from the start of the bout), given
  // what quiet standing would put on it now.
  // Counts heel strikes passed since the last call in heel_strikes().
  // texture: per-site multipliers of the step's loads (1 = none), see wearer::load_texture_sd.
  site_array foot_loads(foot_side f, double t_s, const site_array& standing_n, const site_array& texture);

  // Whether foot f was in swing at the last foot_loads() call for it.
  bool in_swing(foot_side f) const { return swing_[static_cast<std::size_t>(f)]; }

  // Heel strikes since the previous call (both feet), then resets the count.
  int take_heel_strikes();

  const walk_plan& plan() const { return plan_; }
  // Plan time (walk_plan) at real time t_s; t_s must not decrease from call to call.
  double plan_time_at(double t_s);

 private:
  site_array plan_loads(foot_side f, double plan_t_s, const site_array& standing_n, const site_array& texture);
  double locate(double t_s, const time_warp*& inside);

  const wearer* w_;
  walk_plan plan_;
  std::array<std::size_t, 2> cursor_{0, 0};
  std::size_t warp_cursor_ = 0;  // first warp that has not ended yet
  int heel_strikes_ = 0;
  std::array<bool, 2> swing_{false, false};
};

}  // namespace insoled::core
