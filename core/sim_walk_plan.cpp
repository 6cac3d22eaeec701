#include "core/sim_walk_plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace insoled::core {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

void draw_drag(const wearer& w, foot_side f, bool first_step, stance_interval& s, sim_rng& rng) {
  const bool affected = w.has_affected_side && f == w.affected;
  double p = w.has_affected_side ? (affected ? w.drag_probability : 0.08) : w.drag_probability;
  if (first_step) p *= 0.5;  // the first step is taken with care: the foot clears more often
  s.dragged_after = rng.chance(p);
  const double mean = (affected || !w.has_affected_side) ? w.drag_load_fraction : 0.04;
  s.drag_load_n = s.dragged_after ? mean * w.standing_load_n * rng.lognormal(1.0, 0.5) : 0;
}

}  // namespace

walk_plan make_walk_plan(const wearer& w, double distance_m, double speed_scale, sim_rng& rng) {
  walk_plan p;
  p.speed_mps = w.speed_mps * speed_scale * rng.lognormal(1.0, 0.04);
  const double step_m = w.step_length_m * rng.lognormal(1.0, 0.03) * std::sqrt(speed_scale);
  p.cycle_s = 2 * step_m / p.speed_mps;
  p.steps = std::max(2, static_cast<int>(std::lround(distance_m / step_m)));
  const double T = p.cycle_s;
  for (std::size_t f = 0; f < 2; ++f) {
    const bool affected = w.has_affected_side && static_cast<std::size_t>(w.affected) == f;
    p.profile[f] = mix_rollover(affected ? w.flat_foot : 0.0);
  }
  // Hemiparetic patients mostly lead with the affected leg; healthy wearers with either.
  p.first_swing = w.has_affected_side ? (rng.chance(0.7) ? w.affected : other(w.affected))
                                      : (rng.chance(0.5) ? foot_side::left : foot_side::right);
  const foot_side a = p.first_swing, b = other(a);
  const auto ia = static_cast<std::size_t>(a), ib = static_cast<std::size_t>(b);
  const double sf_a = w.stance_fraction[ia], sf_b = w.stance_fraction[ib];

  p.apa_end_s = w.apa_s * rng.lognormal(1.0, 0.12);
  // The first foot-off ends the push-off that follows the APA.
  const double push_s = 0.12 * sf_a * T;
  p.first_foot_off_s = p.apa_end_s + push_s;

  // Heel strikes alternate a, b, a, ...; the step into the affected foot is longer in time for
  // patients (step-time asymmetry), each stride varies by stride_cv.
  std::vector<double> hs;
  hs.reserve(static_cast<std::size_t>(p.steps));
  double t = p.first_foot_off_s + (1 - sf_a) * T * 0.85;  // first swing is a short step
  for (int k = 0; k < p.steps; ++k) {
    hs.push_back(t);
    const foot_side next = (k % 2 == 0) ? b : a;
    double share = 0.5;
    if (w.has_affected_side) share = next == w.affected ? 0.54 : 0.46;
    t += share * T * rng.lognormal(1.0, w.stride_cv);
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
    for (auto& x : s.site_scale) x = rng.lognormal(1.0, 0.12);
    // This foot lifts again only if it strikes again (k + 2 exists); the opposite foot's heel
    // strike k + 1 must come first, so the foot-off is at least a double support after it.
    if (k + 2 < hs.size()) {
      const double swing = (1 - sf) * (hs[k + 2] - hs[k]);
      s.foot_off_s = std::max(hs[k + 2] - swing, hs[k + 1] + 0.04);
      draw_drag(w, f, false, s, rng);
    } else {
      s.foot_off_s = inf;
    }
    list.push_back(s);
  }

  const bool patient = w.group == sim_group::patient;
  // Motion-capture rule: walking from when the trunk starts to move to when it comes to rest.
  // Healthy: the trunk starts during the push-off of the first step (shortly before its foot-off;
  // paper Table 3: TAM -11.8 ms, COP_W -24.8 ms) and comes to rest while the weight settles onto
  // the closing foot, about 0.1 s after the last heel strike (COP_W +193 ms includes this and the
  // window). Patients start moving during the slow weight transfer and come to rest about 0.3 s
  // after the shuffled last step has touched down (TAM -283 ms).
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
