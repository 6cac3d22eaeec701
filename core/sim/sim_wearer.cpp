#include "core/sim/sim_wearer.hpp"

#include <algorithm>
#include <cmath>

namespace insoled::core {

std::string_view to_string(sim_group g) { return g == sim_group::healthy ? "healthy" : "patient"; }

std::string_view to_string(patient_type t) {
  switch (t) {
    case patient_type::hemiparetic: return "hemiparetic";
    case patient_type::parkinsonian: return "parkinsonian";
    case patient_type::mixed: return "mixed";
  }
  return "hemiparetic";
}

namespace {

// Quiet-standing share per site, from the real gaitpdb controls (../shared/data/real, quiet double
// stance): heel carries about 43 %, the metatarsal heads 19 % each, toe 14 %, cuboid 5 %.
constexpr site_array standing_sites_mean{0.14, 0.19, 0.19, 0.05, 0.43};

}  // namespace

wearer make_wearer(sim_group group, std::string subject, seeded_rng& rng, patient_type kind) {
  wearer w;
  w.subject = std::move(subject);
  w.group = group;
  const bool healthy = group == sim_group::healthy;
  const bool pd = !healthy && kind == patient_type::parkinsonian;
  if (!healthy) w.kind = pd ? patient_type::parkinsonian : patient_type::hemiparetic;
  // Table 1: healthy 19 men 1.75 (0.06) m, 9 women 1.61 (0.04) m; patients 1.67 (0.05) m.
  if (healthy)
    w.height_m = rng.chance(19.0 / 28.0) ? rng.normal_clamped(1.75, 0.06, 1.55, 1.98)
                                         : rng.normal_clamped(1.61, 0.04, 1.45, 1.80);
  else
    w.height_m = rng.normal_clamped(1.67, 0.05, 1.50, 1.85);
  w.height_m = std::round(w.height_m * 100) / 100;  // as written in a recording header
  // Table 2 standing modes: 70 N healthy, 80 N patients.
  // Parkinsonian (real gaitpdb PD mode 61 N, controls 64 N): as heavy as the healthy.
  w.standing_load_n = healthy || pd ? rng.normal_clamped(70, 9, 50, 100) : rng.normal_clamped(78, 9, 55, 100);
  for (auto& g : w.sensor_gain) g = std::clamp(rng.lognormal(1.0, 0.10), 0.75, 1.3);
  double sum = 0;
  for (std::size_t k = 0; k < sensors_per_foot; ++k) {
    w.standing_sites[k] = standing_sites_mean[k] * rng.lognormal(1.0, 0.2);
    sum += w.standing_sites[k];
  }
  for (auto& s : w.standing_sites) s /= sum;

  w.sway_ap_sd_m = rng.lognormal(healthy ? 0.003 : 0.004, 0.3);
  w.sway_share_sd = rng.lognormal(healthy ? 0.012 : 0.02, 0.3);
  w.stance_offset_m = rng.normal_clamped(0, 0.008, -0.025, 0.025);
  w.weight_shifts_per_s = rng.lognormal(healthy ? 0.08 : 0.12, 0.3);
  w.fidgets_per_s = rng.lognormal(healthy ? 0.15 : 0.10, 0.4);

  if (healthy) {
    // Table 3: 0.83 (0.08) m/s over the 5 m walk. Step length about 0.30 H.
    w.speed_mps = rng.normal_clamped(0.83, 0.08, 0.6, 1.1);
    w.step_length_m = 0.30 * w.height_m * rng.normal_clamped(1.0, 0.05, 0.85, 1.15);
    w.stride_cv = rng.lognormal(0.018, 0.2);
    const double sf = rng.normal_clamped(0.635, 0.015, 0.59, 0.68);
    w.stance_fraction = {sf + rng.normal(0, 0.005), sf + rng.normal(0, 0.005)};
    w.peak_scale = {rng.normal_clamped(1.0, 0.05, 0.85, 1.15), rng.normal_clamped(1.0, 0.05, 0.85, 1.15)};
    w.right_share = rng.normal_clamped(0.5, 0.03, 0.42, 0.58);
    w.apa_s = rng.normal_clamped(0.45, 0.08, 0.3, 0.65);
    w.load_texture_sd = rng.uniform(0.05, 0.1);
    w.load_rock_sd = rng.uniform(0.02, 0.06);
    w.drag_probability = rng.uniform(0.0, 0.04);
    w.drag_load_fraction = rng.uniform(0.02, 0.05);
  } else if (pd) {
    // Parkinsonian gait, fitted to the real gaitpdb-ga patients (GaPt*, docs/simulator.md):
    // near-normal cadence (real 108 steps/min) with short steps, so 0.6-1.0 m/s; stance 0.69 s,
    // double support about a quarter of the cycle; flatter contact and weaker push-off on both
    // feet, a mild asymmetry, rare drags, more stride-time variability, occasional hesitations.
    w.speed_mps = rng.normal_clamped(0.8, 0.1, 0.6, 1.0);
    const double cadence = rng.normal_clamped(108, 7, 92, 124);
    w.step_length_m = w.speed_mps * 60 / cadence;
    w.stride_cv = rng.lognormal(0.03, 0.25);
    w.has_affected_side = true;  // the more affected side
    w.affected = rng.chance(0.5) ? foot_side::left : foot_side::right;
    const std::size_t a = static_cast<std::size_t>(w.affected);
    // Planned stance 0.67 of the cycle: the TAM-threshold stance comes out some 0.05 shorter
    // (load ramps), at the real 0.63 (0.69 of 1.11 s).
    const double sf = rng.normal_clamped(0.67, 0.015, 0.63, 0.71);
    w.stance_fraction[a] = sf - rng.uniform(0.0, 0.015);
    w.stance_fraction[1 - a] = sf + rng.uniform(0.0, 0.015);
    w.peak_scale[a] = rng.normal_clamped(0.92, 0.05, 0.8, 1.05);
    w.peak_scale[1 - a] = rng.normal_clamped(1.0, 0.05, 0.88, 1.12);
    const double to_unaffected = rng.normal_clamped(0.03, 0.02, 0.0, 0.08);
    w.right_share = 0.5 + (w.affected == foot_side::left ? to_unaffected : -to_unaffected);
    w.apa_s = rng.normal_clamped(0.6, 0.1, 0.4, 0.85);
    w.load_texture_sd = rng.uniform(0.06, 0.12);
    w.load_rock_sd = rng.uniform(0.03, 0.07);
    w.drag_probability = rng.uniform(0.02, 0.12);
    w.drag_load_fraction = rng.uniform(0.02, 0.05);
    w.unaffected_drag_probability = rng.uniform(0.0, 0.05);
    w.unaffected_drag_load_fraction = 0.03;
    w.flat_foot = rng.uniform(0.25, 0.5);
    w.flat_foot_unaffected = w.flat_foot * rng.uniform(0.5, 0.9);
    w.affected_step_share = rng.uniform(0.5, 0.52);
    w.unaffected_step_share = 1 - w.affected_step_share;
    // Real GaPt site peaks (N) toe 14, met1 24, met5 16, mid 15, heel 17 against the controls'
    // 17, 24, 22, 18, 24: weaker heel strike, toe-off and lateral forefoot.
    const double heel = rng.normal_clamped(0.75, 0.06, 0.6, 0.9);
    w.stance_site_scale = {rng.normal_clamped(0.85, 0.06, 0.7, 1.0), 1.0, rng.normal_clamped(0.8, 0.06, 0.65, 0.95),
                           rng.normal_clamped(0.9, 0.06, 0.75, 1.05), heel};
    w.hesitations_per_step = rng.uniform(0.003, 0.015);
  } else {
    // Table 3: 0.29 (0.06) m/s; hemiparetic gait: short steps, long stance on the unaffected
    // side, weight shifted to the unaffected foot, affected foot shuffling (paper section 4).
    w.speed_mps = rng.normal_clamped(0.29, 0.06, 0.15, 0.45);
    w.step_length_m = 0.16 * w.height_m * rng.normal_clamped(1.0, 0.10, 0.75, 1.3);
    w.stride_cv = rng.lognormal(0.035, 0.25);
    w.has_affected_side = true;
    w.affected = rng.chance(0.5) ? foot_side::left : foot_side::right;
    const std::size_t a = static_cast<std::size_t>(w.affected);
    w.stance_fraction[a] = rng.normal_clamped(0.64, 0.03, 0.56, 0.72);
    w.stance_fraction[1 - a] = rng.normal_clamped(0.74, 0.03, 0.66, 0.82);
    w.peak_scale[a] = rng.normal_clamped(0.8, 0.06, 0.65, 0.95);
    w.peak_scale[1 - a] = rng.normal_clamped(1.08, 0.05, 0.95, 1.2);
    const double to_unaffected = rng.normal_clamped(0.10, 0.04, 0.03, 0.2);
    w.right_share = 0.5 + (w.affected == foot_side::left ? to_unaffected : -to_unaffected);
    w.apa_s = rng.normal_clamped(0.7, 0.12, 0.45, 1.0);
    w.load_texture_sd = rng.uniform(0.08, 0.16);
    w.load_rock_sd = rng.uniform(0.04, 0.1);
    w.drag_probability = rng.uniform(0.55, 0.9);
    w.drag_load_fraction = rng.uniform(0.06, 0.16);
    w.flat_foot = rng.uniform(0.3, 0.8);
    w.hesitations_per_step = rng.uniform(0.01, 0.05);
  }
  return w;
}

}  // namespace insoled::core
