#pragma once
// A simulated wearer: body, insoles and the way they stand and walk. Drawn once per subject;
// everything that differs from one stride or trial to the next is drawn later, from these.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/base/seeded_rng.hpp"
#include "core/insole/sensor_layout.hpp"

namespace insoled::core {

enum class sim_group : std::uint8_t { healthy, patient };

std::string_view to_string(sim_group g);  // "healthy" | "patient"

// What kind of patient (group patient only): the paper's hemiparetic stroke survivors (the
// default) or Parkinsonian patients like the real gaitpdb-ga ones (near-normal cadence, short
// steps, flat contact, little drag). `mixed` is a cohort of both, alternating.
enum class patient_type : std::uint8_t { hemiparetic, parkinsonian, mixed };

std::string_view to_string(patient_type t);  // "hemiparetic" | "parkinsonian" | "mixed"

// Sites within one foot, heel to toe order is NOT the wire order: index with the foot offset
// (0 left, 5 right) plus this site index, as in PROTOCOL.md section 1.
inline constexpr std::size_t site_toe = 0, site_met1 = 1, site_met5 = 2, site_mid = 3, site_heel = 4;
using site_array = std::array<double, sensors_per_foot>;

enum class foot_side : std::uint8_t { left = 0, right = 1 };
inline constexpr std::size_t foot_offset(foot_side f) { return f == foot_side::left ? 0 : 5; }
inline constexpr foot_side other(foot_side f) { return f == foot_side::left ? foot_side::right : foot_side::left; }

struct wearer {
  std::string subject;
  sim_group group = sim_group::healthy;
  patient_type kind = patient_type::hemiparetic;  // patients only; never mixed for one wearer
  double height_m = 1.70;
  // Summed load of all ten FSRs in quiet standing (PROTOCOL.md section 4: 50-100 N).
  double standing_load_n = 70;
  // Unit-to-unit FSR sensitivity, multiplies the true site force (1 = nominal).
  std::array<double, sensor_count> sensor_gain{};
  // Share of one foot's quiet-standing load on each site (sums to 1), same for both feet.
  site_array standing_sites{};
  // Share of the standing load on the right foot (0.5 = even); patients lean on the unaffected.
  double right_share = 0.5;
  // Postural sway: sd of the AP COP excursion (m) and of the left/right load share.
  double sway_ap_sd_m = 0.003;
  double sway_share_sd = 0.015;
  // One foot stands a little ahead of the other: constant AP offset of the right foot's COP
  // relative to the left (m), so quiet-standing COP_gradient is not exactly 0.
  double stance_offset_m = 0;
  double weight_shifts_per_s = 0.08;  // rate of spontaneous weight shifts between the feet
  // Rate of quick fidgets in standing (one foot rolls onto its heel or toes by 1-2.5 cm within
  // about 0.1 s, holds, returns): the body wavering that the paper blames for COP_W's standing
  // errors (section 4).
  double fidgets_per_s = 0.05;

  // Walking.
  double speed_mps = 0.83;                            // this wearer's habitual speed for the 5 m walk
  double step_length_m = 0.5;                         // heel strike to opposite heel strike
  double stride_cv = 0.018;                           // step-to-step variation of the step time, on top of the slow
                                                      // drift of the pace within a bout (walk plan)
  std::array<double, 2> stance_fraction{0.61, 0.61};  // of the gait cycle, [left, right]
  std::array<double, 2> peak_scale{1.0, 1.0};         // stance loads relative to a healthy foot
  double apa_s = 0.45;                                // anticipatory postural adjustment before the first foot-off
  // Irregularity of the loading within a step (sd of a fast multiplicative fluctuation per site,
  // correlation time about 60 ms): small for healthy gait, large for the jerky, hesitant loading
  // of hemiparetic gait; it moves each foot's COP and so COP_W in walking (paper Table 2).
  double load_texture_sd = 0.05;
  // Slower irregularity of the stance (correlation time about 150 ms, so it passes a 3 Hz
  // low-pass): the load rocks between rearfoot and forefoot, the COP moving back and forth within
  // the foot. Small in healthy gait; large in the hesitant, fragmented COP path of hemiparetic gait.
  double load_rock_sd = 0.04;

  // Patients (paper section 4): the affected foot shuffles, its forefoot keeps part of its load
  // in swing. For healthy wearers the same model gives rare, light scuffs.
  bool has_affected_side = false;
  foot_side affected = foot_side::left;
  double drag_probability = 0.02;    // per stride of the affected (or any, when healthy) foot
  double drag_load_fraction = 0.03;  // mean forefoot load in a dragged swing, of standing_load_n
  double flat_foot = 0;              // 0 heel strike .. 1 flat-foot contact of the affected foot
  double flat_foot_unaffected = 0;   // the same for the other foot (Parkinsonian: both flatter)
  // Drags of the unaffected foot (per stride) and its mean drag load (of standing_load_n).
  double unaffected_drag_probability = 0.08;
  double unaffected_drag_load_fraction = 0.04;
  // Share of a stride's time taken by the step into the affected foot (0.5 = symmetric).
  double affected_step_share = 0.54, unaffected_step_share = 0.46;
  // Per-site scale of the stance loads of both feet (toe..heel; 1 = the healthy roll-over):
  // Parkinsonian gait has a weaker heel strike and push-off (real GaPt site peaks).
  site_array stance_site_scale{1, 1, 1, 1, 1};
  // Hesitations (patients only): chance per step of a freezing-like stop of 0.4-1 s in double
  // support, the weight shifting between the feet while the trunk keeps moving.
  double hesitations_per_step = 0;
  // Parkinsonian turning and freezing (a setting, off by default; `simulate trials --pd-turns`,
  // issue 13 part 3; docs/simulator.md): turns of 6-10 quick short steps with very short swings
  // (0.1-0.25 s) and long double support, the swing foot often sliding flat on the floor (5-20 %
  // of the standing load spread over the sole), lighter stances; and freezing-like stepping in
  // place (0.8-1.6 s, the weight rocking from foot to foot at 0.7-1.4 Hz until one foot nearly
  // unloads), three times as often on a turn's steps. What the default patient model called
  // standing in real Parkinsonian walking (gaitpdb-ga GaPt03-07: turns and hesitations).
  bool shuffled_turns = false;

  double cadence_steps_min() const { return 60.0 * speed_mps / step_length_m; }
  double cycle_s() const { return 2.0 * step_length_m / speed_mps; }
};

// A wearer of the group, drawn from the cohort spread (paper Table 1 for height; Table 3 for speed).
// `kind` matters for patients only (mixed is taken as hemiparetic here; make_cohort alternates).
// The hemiparetic draws are the same as before patient types existed (same seed, same wearer).
wearer make_wearer(sim_group group, std::string subject, seeded_rng& rng,
                   patient_type kind = patient_type::hemiparetic);

}  // namespace insoled::core
