#include "core/sim/sim_body.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/sim/sim_smooth.hpp"

namespace insoled::core {

body_model::body_model(const wearer& w, seeded_rng rng, double fs_hz)
    : w_(&w), rng_(rng), dt_s_(1.0 / fs_hz), standing_(w, rng_.fork()), off_feet_(w, rng_.fork()) {
  const auto g = make_sensor_geometry(w.height_m);
  for (std::size_t k = 0; k < sensors_per_foot; ++k) site_y_m_[k] = g.y_m[k];
  constexpr double texture_tau_s = 0.06;
  texture_decay_ = std::exp(-dt_s_ / texture_tau_s);
  texture_kick_ = w.load_texture_sd * std::sqrt(1 - texture_decay_ * texture_decay_);
  constexpr double rock_tau_s = 0.15;
  rock_decay_ = std::exp(-dt_s_ / rock_tau_s);
  rock_kick_ = w.load_rock_sd * std::sqrt(1 - rock_decay_ * rock_decay_);
}

void body_model::start(const activity& a) {
  act_ = a;
  t_s_ = 0;
  settled_ = false;
  gait_.reset();
  switch (a.kind) {
    case activity_kind::walk:
      gait_.emplace(*w_, make_walk_plan(*w_, a.distance_m, a.speed_scale, rng_, a.turn_every_m));
      duration_s_ = gait_->plan().duration_s();
      break;
    case activity_kind::sit:
      // After sit_down the spell's posture is already drawn (sit_down ends in it).
      if (!sit_prepared_) off_feet_.start(a.kind);
      sit_prepared_ = false;
      duration_s_ = a.duration_s;
      break;
    case activity_kind::lie:
    case activity_kind::not_worn:
      off_feet_.start(a.kind);
      duration_s_ = a.duration_s;
      break;
    case activity_kind::sit_down:
      off_feet_.start(activity_kind::sit);
      sit_prepared_ = true;
      duration_s_ = a.duration_s;
      break;
    case activity_kind::stand_up:
      transition_from_ = off_feet_.sitting_loads();
      duration_s_ = a.duration_s;
      break;
    default: duration_s_ = a.duration_s;
  }
}

force_array body_model::standing_loads(const standing_pose& p) const {
  const double load = w_->standing_load_n;
  const auto l = standing_site_loads(*w_, site_y_m_, load * (1 - p.right_share), p.tilt_l_m);
  const auto r = standing_site_loads(*w_, site_y_m_, load * p.right_share, p.tilt_r_m);
  force_array out;
  for (std::size_t k = 0; k < sensors_per_foot; ++k) {
    out[k] = l[k];
    out[5 + k] = r[k];
  }
  return out;
}

body_sample body_model::step() {
  const double t = t_s_;
  t_s_ += dt_s_;
  body_sample out;
  const standing_pose quiet = standing_.step(dt_s_);
  switch (act_.kind) {
    case activity_kind::stand:
      out.force_n = standing_loads(quiet);
      out.state = 0;
      break;
    case activity_kind::walk: {
      const auto& plan = gait_->plan();
      const double pt = gait_->plan_time_at(t);
      const auto stand = standing_loads(gait_->apa_pose(quiet, pt));
      for (const foot_side f : {foot_side::left, foot_side::right}) {
        const std::size_t o = foot_offset(f);
        site_array s;
        for (std::size_t k = 0; k < sensors_per_foot; ++k) s[k] = stand[o + k];
        site_array texture;
        for (std::size_t k = 0; k < sensors_per_foot; ++k) {
          double& x = texture_[o + k];
          x = texture_decay_ * x + texture_kick_ * rng_.normal();
          texture[k] = std::max(0.0, 1 + x);
        }
        auto loads = gait_->foot_loads(f, t, s, texture);
        // Heel-toe rocking: load moves between rearfoot and forefoot, the foot's total kept.
        double& rock = rock_[static_cast<std::size_t>(f)];
        rock = rock_decay_ * rock + rock_kick_ * rng_.normal();
        const double rear = loads[site_mid] + loads[site_heel];
        const double front = loads[site_toe] + loads[site_met1] + loads[site_met5];
        // Only while stepping: not in the APA before the first foot-off, faded out while the weight
        // settles after the last heel strike (standing COP_W stays that of standing).
        const double stepping =
            smoothstep((pt - plan.apa_end_s) / 0.2) * (1 - smoothstep((pt - plan.last_heel_strike_s) / 0.3));
        const double moved = std::clamp(rock, -0.9, 0.9) * stepping * std::min(front, rear);
        if (front > 0 && rear > 0) {
          for (std::size_t k = 0; k < sensors_per_foot; ++k)
            loads[k] *= (k == site_mid || k == site_heel) ? (rear - moved) / rear : (front + moved) / front;
        }
        for (std::size_t k = 0; k < sensors_per_foot; ++k) out.force_n[o + k] = loads[k];
      }
      out.heel_strikes = gait_->take_heel_strikes();
      out.swing = {gait_->in_swing(foot_side::left), gait_->in_swing(foot_side::right)};
      out.state = (pt >= plan.label_start_s && pt < plan.label_end_s) ? 1 : 0;
      out.walk_s = pt - plan.first_foot_off_s;
      if (!settled_ && pt >= plan.last_heel_strike_s) {
        // Settling after the stop: more sway for a second or two (paper section 4).
        standing_.excite(w_->group == sim_group::patient ? 2.0 : 1.0, 0.8);
        settled_ = true;
      }
      break;
    }
    case activity_kind::sit:
    case activity_kind::lie:
    case activity_kind::not_worn:
      out.force_n = off_feet_.step(dt_s_);
      out.state = 2;
      break;
    case activity_kind::stand_up:
    case activity_kind::sit_down: {
      const bool up = act_.kind == activity_kind::stand_up;
      const double u = std::min(1.0, t / duration_s_);
      const double b = smoothstep(up ? u : 1 - u);  // 0 seated .. 1 standing
      standing_pose p = quiet;
      // Seat-off loads the forefoot and overshoots; sitting down goes back onto the heels.
      const double bump = std::sin(std::numbers::pi * b);
      p.tilt_l_m += (up ? 0.02 : -0.015) * bump;
      p.tilt_r_m += (up ? 0.02 : -0.015) * bump;
      auto stand = standing_loads(p);
      const auto seat = up ? transition_from_ : off_feet_.sitting_loads();
      for (std::size_t i = 0; i < sensor_count; ++i)
        out.force_n[i] = seat[i] + b * (stand[i] * (1 + 0.12 * bump) - seat[i]);
      out.state = b >= 0.5 ? 0 : 2;
      if (up && !settled_ && b >= 0.99) {
        standing_.excite(1.5, 1.5);
        settled_ = true;
      }
      break;
    }
  }
  return out;
}

}  // namespace insoled::core
