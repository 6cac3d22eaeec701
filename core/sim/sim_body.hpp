#pragma once
// The wearer's body on the insoles: plays one activity after another and gives, per sample, the
// true load on each of the ten sites and the reference state (the motion-capture label).

#include <optional>

#include "core/recording/recording.hpp"
#include "core/sim/sim_activity.hpp"
#include "core/sim/sim_gait.hpp"
#include "core/sim/sim_off_feet.hpp"
#include "core/sim/sim_standing.hpp"

namespace insoled::core {

struct body_sample {
  force_array force_n{};                    // true site loads, before the sensors (N)
  std::int8_t state = 0;                    // 0 standing, 1 walking, 2 off feet (PROTOCOL.md section 6)
  int heel_strikes = 0;                     // heel strikes in this sample (steps)
  std::array<bool, 2> swing{false, false};  // [left, right] foot in swing (walking only)
  // Walking only: plan seconds since the bout's first foot-off (negative in the APA before it).
  std::optional<double> walk_s;
};

// Not thread-safe. `w` must outlive the model.
class body_model {
 public:
  // REQUIRES: fs_hz > 0.
  body_model(const wearer& w, seeded_rng rng, double fs_hz);

  // Begins `a`; the previous activity is abandoned where it is (scenarios chain activities so
  // that each starts in the posture the previous one ended in: walks and stands on the feet,
  // stand_up after an off-feet spell, sit_down before one).
  void start(const activity& a);
  bool activity_done() const { return t_s_ >= duration_s_; }

  // The next sample of the current activity.
  body_sample step();

  activity_kind current_activity() const { return act_.kind; }
  // The current walk's plan, when walking.
  const walk_plan* current_walk() const { return gait_ ? &gait_->plan() : nullptr; }

 private:
  force_array standing_loads(const standing_pose& p) const;

  const wearer* w_;
  seeded_rng rng_;
  double dt_s_;
  site_array site_y_m_{};
  standing_model standing_;
  off_feet_model off_feet_;
  std::optional<gait_model> gait_;
  activity act_{};
  double t_s_ = 0, duration_s_ = 0;
  bool settled_ = false;
  bool sit_prepared_ = false;
  force_array transition_from_{};
  force_array texture_{};  // per-site OU state of the step-load irregularity
  double texture_decay_ = 0, texture_kick_ = 0;
  std::array<double, 2> rock_{};  // per-foot OU state of the heel-toe rocking (wearer::load_rock_sd)
  double rock_decay_ = 0, rock_kick_ = 0;
};

}  // namespace insoled::core
