#include "core/sim/sim_walk_plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace insoled::core {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

void draw_drag(const wearer& w, foot_side f, bool first_step, stance_interval& s, seeded_rng& rng) {
  const bool affected = w.has_affected_side && f == w.affected;
  double p = w.has_affected_side ? (affected ? w.drag_probability : w.unaffected_drag_probability) : w.drag_probability;
  if (first_step) p *= 0.5;  // the first step is taken with care: the foot clears more often
  s.dragged_after = rng.chance(p);
  const double mean = (affected || !w.has_affected_side) ? w.drag_load_fraction : w.unaffected_drag_load_fraction;
  s.drag_load_n = s.dragged_after ? mean * w.standing_load_n * rng.lognormal(1.0, 0.5) : 0;
}

// Which steps of the bout belong to a turn. A turn (real gaitpdb-ga laps, one about every 25 s:
// GaCo01 at 26.6-29.1 s) takes 3-5 short pivot steps; they cover about a third of a step length
// each, so a bout with turns has more steps than its straight distance needs.
// With wearer::shuffled_turns a turn takes 6-10 quick short steps instead (en-bloc turning).
std::vector<bool> turning_steps(int straight_steps, double step_m, double distance_m, double turn_every_m, int& turns,
                                bool shuffled, seeded_rng& rng) {
  std::vector<bool> out(static_cast<std::size_t>(straight_steps), false);
  turns = 0;
  if (turn_every_m <= 0) return out;
  std::vector<std::size_t> at;
  for (double d = turn_every_m; d < distance_m - 1.0; d += turn_every_m)
    at.push_back(static_cast<std::size_t>(std::clamp<long>(std::lround(d / step_m), 2, straight_steps - 1)));
  for (auto it = at.rbegin(); it != at.rend(); ++it) {
    const int n = shuffled ? 6 + static_cast<int>(rng.uniform() * 5) : 3 + static_cast<int>(rng.uniform() * 3);
    out.insert(out.begin() + static_cast<std::ptrdiff_t>(*it), static_cast<std::size_t>(n), true);
    ++turns;
  }
  return out;
}

}  // namespace

double walk_plan::duration_s() const {
  if (warps.empty()) return end_s;
  const auto& w = warps.back();
  return end_s + (w.real_s - w.plan_s) + w.duration_s * (1 - w.rate);
}

double plan_time(const walk_plan& p, double t, const time_warp** inside) {
  double extra = 0;  // real minus plan time before t
  if (inside) *inside = nullptr;
  for (const auto& w : p.warps) {
    if (t < w.real_s) break;
    if (t < w.real_s + w.duration_s) {
      if (inside) *inside = &w;
      return w.plan_s + (t - w.real_s) * w.rate;
    }
    extra = (w.real_s - w.plan_s) + w.duration_s * (1 - w.rate);
  }
  return t - extra;
}

walk_plan make_walk_plan(const wearer& w, double distance_m, double speed_scale, seeded_rng& rng, double turn_every_m) {
  walk_plan p;
  const bool patient = w.group == sim_group::patient;
  const bool pd = patient && w.kind == patient_type::parkinsonian;
  // Pace differs from bout to bout (within a trial series and across a day).
  p.speed_mps = w.speed_mps * speed_scale * rng.lognormal(1.0, 0.05);
  const double step_m = w.step_length_m * rng.lognormal(1.0, 0.03) * std::sqrt(speed_scale);
  p.cycle_s = 2 * step_m / p.speed_mps;
  const int straight_steps = std::max(2, static_cast<int>(std::lround(distance_m / step_m)));
  const auto turning = turning_steps(straight_steps, step_m, distance_m, turn_every_m, p.turns, w.shuffled_turns, rng);
  p.steps = static_cast<int>(turning.size());
  const double T = p.cycle_s;
  for (std::size_t f = 0; f < 2; ++f) {
    const bool affected = w.has_affected_side && static_cast<std::size_t>(w.affected) == f;
    p.profile[f] = mix_rollover(affected ? w.flat_foot : w.flat_foot_unaffected);
  }
  // Hemiparetic patients mostly lead with the affected leg (Parkinsonian: either); healthy wearers
  // with either.
  p.first_swing = w.has_affected_side ? (rng.chance(pd ? 0.5 : 0.7) ? w.affected : other(w.affected))
                                      : (rng.chance(0.5) ? foot_side::left : foot_side::right);
  const foot_side a = p.first_swing, b = other(a);
  const auto ia = static_cast<std::size_t>(a), ib = static_cast<std::size_t>(b);
  const double sf_a = w.stance_fraction[ia], sf_b = w.stance_fraction[ib];

  p.apa_end_s = w.apa_s * rng.lognormal(1.0, 0.12);
  // The first foot-off ends the push-off that follows the APA.
  const double push_s = 0.12 * sf_a * T;
  p.first_foot_off_s = p.apa_end_s + push_s;

  // Heel strikes alternate a, b, a, ...; the step into the affected foot is longer in time for
  // patients (step-time asymmetry). Step times vary in two ways, as in real walking: the pace
  // drifts slowly through the bout (an AR(1) of the log step time over about six steps) and each
  // step varies on its own by stride_cv. Real stride-time CV (gaitpdb-ga, robust, straight
  // walking): controls 1.4-3.7 %, PD 2.6-7.8 %. Turn steps take a little longer.
  std::vector<double> hs;
  hs.reserve(turning.size());
  const double drift_sd = patient ? 0.03 : 0.02, drift_rho = 0.85;
  double drift = drift_sd * rng.normal();
  double t = p.first_foot_off_s + (1 - sf_a) * T * 0.85;  // first swing is a short step
  for (std::size_t k = 0; k < turning.size(); ++k) {
    hs.push_back(t);
    const foot_side next = (k % 2 == 0) ? b : a;
    double share = 0.5;
    if (w.has_affected_side) share = next == w.affected ? w.affected_step_share : w.unaffected_step_share;
    drift = drift_rho * drift + std::sqrt(1 - drift_rho * drift_rho) * drift_sd * rng.normal();
    const bool turn_step = k + 1 < turning.size() && turning[k + 1];
    // Turn steps take a little longer; shuffled (Parkinsonian) turn steps are quick and short.
    const double turn_scale = !turn_step ? 1.0 : w.shuffled_turns ? rng.uniform(0.75, 1.0) : rng.uniform(1.0, 1.2);
    t += share * T * std::exp(drift) * rng.lognormal(1.0, w.stride_cv) * turn_scale;
  }
  p.last_heel_strike_s = hs.back();

  // Stances. Foot a: a virtual first stance ending at the first foot-off; foot b: a virtual one
  // ending before a's first heel strike plus the double support.
  auto& sa = p.stances[ia];
  auto& sb = p.stances[ib];
  auto virtual_stance = [](double foot_off_s, double stance_s) {
    stance_interval s;
    s.heel_strike_s = foot_off_s - stance_s;
    s.foot_off_s = foot_off_s;
    s.stance_s = stance_s;
    return s;
  };
  sa.push_back(virtual_stance(p.first_foot_off_s, sf_a * T));
  draw_drag(w, a, true, sa.back(), rng);
  const double fo_b = hs[0] + std::max(0.06, (sf_b - 0.5) * T);
  sb.push_back(virtual_stance(fo_b, sf_b * T));
  draw_drag(w, b, true, sb.back(), rng);
  for (std::size_t k = 0; k < hs.size(); ++k) {
    const foot_side f = (k % 2 == 0) ? a : b;
    const auto fi = static_cast<std::size_t>(f);
    auto& list = p.stances[fi];
    const double sf = w.stance_fraction[fi];
    stance_interval s;
    s.heel_strike_s = hs[k];
    s.stance_s = sf * T;
    s.load_scale = w.peak_scale[fi] * rng.lognormal(1.0, 0.06);
    for (std::size_t i = 0; i < sensors_per_foot; ++i)
      s.site_scale[i] = w.stance_site_scale[i] * rng.lognormal(1.0, 0.12);
    s.turning = turning[k];
    if (s.turning) {
      // A pivot step: the foot turns on its heel or forefoot, so the load sits on the heel more
      // than in a straight step and shifts to one side of the forefoot (the COP rotates).
      const double side = rng.uniform(-0.4, 0.4);
      s.site_scale[site_heel] *= rng.uniform(1.1, 1.5);
      s.site_scale[site_toe] *= rng.uniform(0.5, 0.9);
      s.site_scale[site_met1] *= 1 + side;
      s.site_scale[site_met5] *= 1 - side;
      if (w.shuffled_turns) s.load_scale *= rng.uniform(0.7, 0.9);  // real PD turn stances: lighter
    }
    // This foot lifts again only if it strikes again (k + 2 exists); the opposite foot's heel
    // strike k + 1 must come first, so the foot-off is at least a double support after it.
    if (k + 2 < hs.size()) {
      double swing = (1 - sf) * (hs[k + 2] - hs[k]);
      // A shuffled turn step barely lifts the foot: a very short swing, a long double support.
      if (s.turning && w.shuffled_turns) swing = std::min(swing, rng.uniform(0.1, 0.25));
      s.foot_off_s = std::max(hs[k + 2] - swing, hs[k + 1] + 0.04);
      // The roll-over follows this stride's own timing (the pace drifts), so the foot is still
      // loaded until it lifts.
      s.stance_s = s.foot_off_s - s.heel_strike_s;
      draw_drag(w, f, false, s, rng);
      if (s.turning && w.shuffled_turns && rng.chance(0.7)) {
        // The Parkinsonian turn's "swing" foot often slides flat (real GaPt07 50.2-50.6 s: 6-14 N
        // spread over the sole for half a second while the other foot carries the weight).
        s.dragged_after = true;
        s.slide_flat = true;
        s.drag_load_n = w.standing_load_n * rng.uniform(0.05, 0.2);
      } else if (s.turning && !s.dragged_after && rng.chance(0.6)) {
        // In a turn the swing foot often keeps a light contact while it pivots (real turns:
        // 1-6 N on the heel or the forefoot of the "swing" foot).
        s.dragged_after = true;
        s.pivot_on_heel = rng.chance(0.5);
        s.drag_load_n = w.standing_load_n * rng.uniform(0.02, 0.08);
      }
    } else {
      s.foot_off_s = inf;
      if (k >= 2) s.stance_s = sf * (hs[k] - hs[k - 2]);  // the pace of the last stride
    }
    list.push_back(s);
  }

  // Slowed weight transfers in turns and hesitations, all in double support: after a heel strike
  // and before the trailing foot lifts. Real turns: double support of 0.4-0.9 s with the load
  // moving slowly across (GaCo01 27.2-28.0 s); real PD hesitations: 0.4-1 s with both feet
  // loaded and the weight shifting back and forth (GaPt03 61.9-63.5 s).
  for (std::size_t k = 1; k + 2 < hs.size(); ++k) {
    const auto& lead = p.stances[static_cast<std::size_t>((k % 2 == 0) ? a : b)];
    const auto& trail = p.stances[static_cast<std::size_t>((k % 2 == 0) ? b : a)];
    const auto& s = lead[k / 2 + 1];  // stance k of its foot (after the virtual first)
    const auto it = std::find_if(trail.begin(), trail.end(), [&](const stance_interval& x) {
      return x.heel_strike_s < hs[k] && x.foot_off_s > hs[k];
    });
    if (it == trail.end()) continue;
    const double ds = it->foot_off_s - hs[k];
    const double last_end =
        p.warps.empty() ? -inf : p.warps.back().plan_s + p.warps.back().duration_s * p.warps.back().rate;
    if (hs[k] <= last_end) continue;
    time_warp wp;
    const double hesitation_chance = w.hesitations_per_step * (w.shuffled_turns && s.turning ? 3 : 1);
    if (patient && rng.chance(hesitation_chance)) {
      wp.hesitation = true;
      wp.plan_s = hs[k] + 0.3 * ds;
      wp.rate = rng.uniform(0.03, 0.1);
      if (w.shuffled_turns) {
        // Freezing-like stepping in place (real GaPt03 63.1-64.2 s: each foot in turn unloads to
        // a few newtons and reloads, about once a second, for over a second).
        wp.duration_s = std::min(rng.uniform(0.8, 1.6), 0.4 * ds / wp.rate);
        wp.sway_period_s = rng.uniform(0.7, 1.4);
        wp.sway_share = rng.uniform(0.6, 0.9);
      } else {
        wp.duration_s = std::min(rng.uniform(0.4, 1.0), 0.4 * ds / wp.rate);
        wp.sway_period_s = rng.uniform(0.35, 0.7);
        wp.sway_share = rng.uniform(0.1, 0.3);
      }
      ++p.hesitations;
    } else if (s.turning) {
      wp.plan_s = hs[k] + 0.1 * ds;
      wp.rate = rng.uniform(0.25, 0.5);
      wp.duration_s = 0.8 * ds / wp.rate;
    } else {
      continue;
    }
    p.warps.push_back(wp);
  }
  double extra = 0;
  for (auto& wp : p.warps) {
    wp.real_s = wp.plan_s + extra;
    extra += wp.duration_s * (1 - wp.rate);
  }

  // Motion-capture rule: walking from when the trunk starts to move to when it comes to rest.
  // Healthy: the trunk starts during the push-off of the first step (shortly before its foot-off;
  // paper Table 3: TAM -11.8 ms, COP_W -24.8 ms) and comes to rest while the weight settles onto
  // the closing foot, about 0.1 s after the last heel strike (COP_W +193 ms includes this and the
  // window). Patients start moving during the slow weight transfer and come to rest about 0.3 s
  // after the shuffled last step has touched down (TAM -283 ms). Turns and hesitations are
  // walking: the trunk keeps moving.
  // Parkinsonian patients walk at a near-normal pace: the trunk comes to rest soon after the last
  // step (real GaPt09: labelled standing 0.2 s after it), while the weight still evens out.
  if (pd) {
    p.label_start_s = p.first_foot_off_s - rng.normal_clamped(0.05, 0.02, 0.0, 0.1);
    p.label_end_s = p.last_heel_strike_s + rng.normal_clamped(0.15, 0.05, 0.05, 0.3);
    p.settle_s = rng.uniform(0.5, 0.9);
    p.end_s = std::max(p.label_end_s, p.last_heel_strike_s + p.settle_s) + 0.05;
    return p;
  }
  p.label_start_s = patient ? p.first_foot_off_s - rng.normal_clamped(0.07, 0.03, 0.0, 0.15)
                            : p.first_foot_off_s - rng.normal_clamped(0.5 * push_s, 0.01, 0.0, push_s);
  p.label_end_s = patient ? p.last_heel_strike_s + rng.normal_clamped(0.28, 0.10, 0.05, 0.6)
                          : p.last_heel_strike_s + rng.normal_clamped(0.12, 0.04, 0.03, 0.25);
  // After the last step the weight evens out between the feet over about half a second or more
  // (real gaitpdb and Moticon stops), mostly after the trunk has come to rest.
  p.settle_s = patient ? rng.uniform(0.5, 0.9) : rng.uniform(0.3, 0.7);
  p.end_s = std::max(p.label_end_s, p.last_heel_strike_s + p.settle_s) + 0.05;
  return p;
}

}  // namespace insoled::core
