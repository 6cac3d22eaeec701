#include "core/sim/sim_gait.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "core/sim/sim_smooth.hpp"

namespace insoled::core {

namespace {

constexpr double pi = std::numbers::pi;
// Where a dragging forefoot's load sits (toe, 1st and 5th metatarsal): on the metatarsal heads as
// the foot leaves push-off, rolling onto the toe as the leg swings through (u = 0 .. 1 of the swing).
site_array drag_sites(double u) {
  const double v = std::clamp(u, 0.0, 1.0);
  return {0.25 + 0.45 * v, 0.45 - 0.25 * v, 0.30 - 0.20 * v, 0, 0};
}
// A pivot on the heel in a turn.
constexpr site_array pivot_sites{0, 0.05, 0.1, 0.25, 0.6};
// A flat sliding sole in a shuffled (Parkinsonian) turn: all five sites, the midfoot most (GaPt07).
constexpr site_array slide_sites{0.15, 0.25, 0.15, 0.3, 0.15};

// The vertical force of a stance has two humps (weight acceptance and push-off) around a
// mid-stance valley. In the real gaitpdb-ga controls the total of both feet is about 1.04 times
// quiet standing in double support (median, both feet above 10 N) and 0.72 times in single
// support; the site bumps alone gave 1.08 and 0.91 (single support too heavy, no valley). This
// gain on the whole foot deepens mid-stance (about 45 % of stance) and adds a slight
// weight-acceptance peak, keeping each site's timing: simulated now 1.08 and 0.72.
double stance_envelope(double phase) {
  auto bell = [](double x, double c, double w) {
    const double z = (x - c) / w;
    return std::exp(-0.5 * z * z);
  };
  return 1 + 0.05 * bell(phase, 0.13, 0.08) - 0.3 * bell(phase, 0.45, 0.12);
}

site_array template_loads(const rollover_profile& p, double phase, double scale_n, const site_array& texture,
                          const site_array& site_scale) {
  site_array out;
  const double env = stance_envelope(phase);
  for (std::size_t k = 0; k < sensors_per_foot; ++k)
    out[k] = bump_load(p[k], phase) * scale_n * texture[k] * site_scale[k] * env;
  return out;
}

site_array blend(const site_array& a, const site_array& b, double alpha) {
  site_array out;
  for (std::size_t k = 0; k < sensors_per_foot; ++k) out[k] = a[k] + alpha * (b[k] - a[k]);
  return out;
}

}  // namespace

gait_model::gait_model(const wearer& w, walk_plan plan) : w_(&w), plan_(std::move(plan)) {}

standing_pose gait_model::apa_pose(standing_pose q, double t) const {
  const double u = t / plan_.apa_end_s;
  double toward_swing = 0, tilt = 0;
  if (u < 0.45) {
    const double s = std::sin(pi * u / 0.45);
    toward_swing = 0.12 * s;
    tilt = -0.012 * s;  // toward the heels
  } else {
    const double s = smoothstep((u - 0.45) / 0.55);
    toward_swing = -0.4 * s;
    tilt = 0.006 * s;
  }
  const double sign = plan_.first_swing == foot_side::right ? 1 : -1;
  q.right_share = std::clamp(q.right_share + sign * toward_swing, 0.02, 0.98);
  q.tilt_l_m += tilt;
  q.tilt_r_m += tilt;
  return q;
}

int gait_model::take_heel_strikes() { return std::exchange(heel_strikes_, 0); }

site_array gait_model::foot_loads(foot_side f, double t_real, const site_array& standing_n, const site_array& texture) {
  const time_warp* warp = nullptr;
  const double t = locate(t_real, warp);
  auto out = plan_loads(f, t, standing_n, texture);
  if (warp && warp->hesitation) {
    // Hesitation: the weight shifts between the feet and each foot rocks between heel and toe.
    const double tau = t_real - warp->real_s;
    const double fade = std::sqrt(std::sin(pi * std::clamp(tau / warp->duration_s, 0.0, 1.0)));
    const double wave = std::sin(2 * pi * tau / warp->sway_period_s);
    const double sign = f == foot_side::left ? 1 : -1;
    const double gain = 1 + sign * warp->sway_share * fade * wave;
    const double rock = 0.25 * fade * std::cos(2 * pi * tau / warp->sway_period_s) * sign;
    for (std::size_t k = 0; k < sensors_per_foot; ++k) {
      const double r = (k == site_mid || k == site_heel) ? 1 - rock : 1 + rock;
      out[k] *= std::max(0.0, gain * r);
    }
  }
  return out;
}

double gait_model::plan_time_at(double t_real) {
  const time_warp* warp = nullptr;
  return locate(t_real, warp);
}

double gait_model::locate(double t, const time_warp*& inside) {
  // Same result as plan_time(), in O(1) per sample: times only move forward.
  const auto& ws = plan_.warps;
  while (warp_cursor_ < ws.size() && t >= ws[warp_cursor_].real_s + ws[warp_cursor_].duration_s) ++warp_cursor_;
  inside = nullptr;
  if (warp_cursor_ < ws.size() && t >= ws[warp_cursor_].real_s) {
    const auto& w = ws[warp_cursor_];
    inside = &w;
    return w.plan_s + (t - w.real_s) * w.rate;
  }
  if (warp_cursor_ == 0) return t;
  const auto& w = ws[warp_cursor_ - 1];
  return t - ((w.real_s - w.plan_s) + w.duration_s * (1 - w.rate));
}

site_array gait_model::plan_loads(foot_side f, double t, const site_array& standing_n, const site_array& texture) {
  const auto fi = static_cast<std::size_t>(f);
  const auto& list = plan_.stances[fi];
  auto& i = cursor_[fi];
  while (i + 1 < list.size() && t >= list[i + 1].heel_strike_s) {
    ++i;
    ++heel_strikes_;
  }
  const auto& s = list[i];
  const double load_n = w_->standing_load_n * s.load_scale;
  const auto& prof = plan_.profile[fi];
  swing_[fi] = t >= s.foot_off_s;

  if (t >= s.foot_off_s) {
    // Swing, until the next heel strike: unloaded, or the forefoot dragging.
    if (!s.dragged_after) return {};
    const double next_hs = i + 1 < list.size() ? list[i + 1].heel_strike_s : s.foot_off_s + 0.5;
    const double u = std::clamp((t - s.foot_off_s) / (next_hs - s.foot_off_s), 0.0, 1.0);
    const double env = std::pow(std::sin(pi * u), 0.3) * (1 + 0.2 * std::sin(6 * pi * u + s.drag_load_n));
    const site_array shape = s.slide_flat ? slide_sites : s.pivot_on_heel ? pivot_sites : drag_sites(u);
    site_array out;
    for (std::size_t k = 0; k < sensors_per_foot; ++k) out[k] = shape[k] * s.drag_load_n * env * texture[k];
    return out;
  }

  double phase = (t - s.heel_strike_s) / s.stance_s;
  if (i == 0) {
    // The stance the bout starts in: quiet standing blends into this foot's push-off.
    const bool swings_first = f == plan_.first_swing;
    const double ramp_s = swings_first                       ? (plan_.first_foot_off_s - plan_.apa_end_s)
                          : plan_.stances[1 - fi].size() > 1 ? plan_.stances[1 - fi][1].heel_strike_s - plan_.apa_end_s
                                                             : 0.3;
    const double alpha = smoothstep((t - plan_.apa_end_s) / ramp_s);
    phase = std::clamp(phase, 0.0, 1.0);
    return blend(standing_n, template_loads(prof, phase, load_n, texture, s.site_scale), alpha);
  }
  if (std::isinf(s.foot_off_s)) {
    // The last stance: the roll-over stops where it is, then blends into quiet standing.
    const double freeze = s.heel_strike_s >= plan_.last_heel_strike_s
                              ? 0.35
                              : std::min(0.9, (plan_.last_heel_strike_s - s.heel_strike_s) / s.stance_s);
    phase = std::min(phase, freeze);
    const double alpha = smoothstep((t - plan_.last_heel_strike_s) / plan_.settle_s);
    return blend(template_loads(prof, phase, load_n, texture, s.site_scale), standing_n, alpha);
  }
  return template_loads(prof, phase, load_n, texture, s.site_scale);
}

}  // namespace insoled::core
