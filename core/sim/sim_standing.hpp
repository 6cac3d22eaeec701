#pragma once
// Quiet standing: postural sway (COP moves a few millimetres at below 1 Hz), slow weight shifts
// between the feet with occasional larger ones, and more sway just after stopping (settling).

#include "core/base/seeded_rng.hpp"
#include "core/sim/sim_wearer.hpp"

namespace insoled::core {

// Where the standing load goes at one instant.
struct standing_pose {
  double right_share = 0.5;  // share of the standing load on the right foot
  double tilt_l_m = 0;       // AP shift of the left foot's COP from its quiet position (m, + forward)
  double tilt_r_m = 0;
};

// Not thread-safe. Deterministic for a given wearer and rng state.
class standing_model {
 public:
  standing_model(const wearer& w, seeded_rng rng);

  // Advances by dt_s seconds and returns the pose.
  standing_pose step(double dt_s);

  // Multiplies sway by (1 + extra) decaying with time constant tau_s: settling after a stop.
  void excite(double extra, double tau_s);

 private:
  struct ou {
    double x = 0, tau_s = 1, sd = 0;
    double step(double dt_s, double scale, seeded_rng& rng);
  };
  const wearer* w_;
  seeded_rng rng_;
  ou ap_fast_, ap_slow_, ap_diff_, share_;
  double shift_ = 0, shift_target_ = 0;
  double extra_ = 0, extra_tau_s_ = 1;
  double fidget_ = 0, fidget_target_ = 0, fidget_hold_s_ = 0;
};

// Per-site loads (N) of one foot carrying foot_load_n, its COP moved by tilt_m along the foot:
// the wearer's standing shares tilted exponentially towards the toe (tilt > 0) or heel (< 0).
// site_y_m: the five sites' y (sensor order toe..heel).
site_array standing_site_loads(const wearer& w, const site_array& site_y_m, double foot_load_n, double tilt_m);

}  // namespace insoled::core
