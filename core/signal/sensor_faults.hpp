#pragma once
// Per-sensor faults found from walking (docs/classifiers.md): a sensor that reads nothing while the
// rest of its foot is loaded (dead), one that does not change (stuck), one pinned at full scale
// (saturated), one whose reading is far noisier, for the load it carries, than its neighbours'
// (erratic), and one whose channel is exchanged with its mirror's on the other insole (swapped:
// it goes with the other foot; toe, metatarsals and cuboid, not the heel, see below).
//
// Evidence comes only from strides: for each sensor, the rest of its foot (the other four) is cut
// into swing (below swing_share of its recent stance peak) and stance (above stance_share); each
// swing-to-swing cycle of plausible timing gives a verdict for the sensor, and a sensor is
// declared faulty when at least declare_of of its last window cycles give the same fault, and
// clear again when at most clear_of of them give any. A healthy stride takes about 1.1 s, a slow
// patient's up to 2.5 s, so the 8 cycles of the window take 9-20 s of walking: within 30 s.
// Standing, sitting and shuffling without swings give no evidence and change nothing.
//
// Not thread-safe; one per stream. O(1) per sample.

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "core/insole/sensor_layout.hpp"

namespace insoled::core {

// Stored as its number (db learnt_state): new kinds go at the end.
enum class sensor_fault : std::uint8_t { none, dead, stuck, saturated, erratic, swapped };
inline constexpr sensor_fault last_sensor_fault = sensor_fault::swapped;
// "none", "dead", "stuck", "saturated", "erratic", "swapped"
std::string_view fault_name(sensor_fault f);

using sensor_fault_array = std::array<sensor_fault, sensor_count>;

// Bit k set: sensor k (sensor order) has a fault. 0: every sensor is sound.
std::uint16_t faulty_mask(const sensor_fault_array& f);
// The names (sensor_names) of the sensors set in `mask`, joined by `sep`; "" for 0.
std::string faulty_names(std::uint16_t mask, std::string_view sep);

// The faults as they stand and since when each was declared (the time of the sample that
// declared it, in the caller's clock; 0 for a sound sensor).
struct sensor_fault_state {
  sensor_fault_array fault{};
  std::array<double, sensor_count> since_t_s{};

  bool operator==(const sensor_fault_state&) const = default;
};

class sensor_fault_detector {
 public:
  static constexpr double stance_share = 0.4;
  static constexpr double swing_share = 0.25;
  static constexpr double min_peak_n = 8;  // the rest of a foot in stance carries more
  static constexpr double initial_peak_n = 20;
  static constexpr double min_swing_s = 0.15, max_swing_s = 2.0;
  static constexpr double min_stance_s = 0.2, max_stance_s = 3.0;
  static constexpr double dead_share = 0.02;      // peak below this share of the rest's: dead
  static constexpr double stuck_range_n = 0.005;  // no change at all over a cycle (and not zero)
  // Erratic: noise is what a sensor reads beyond its smooth loading curve, measured as the mean
  // |second difference| per sample; a sensor's noise scales with the load it carries (a pressure
  // cell's quantum is pressure times its area, an FSR's drift a share of its reading: the Moticon
  // heel, two large cells under the most loaded site, reads 2-3 times its neighbours' noise in N
  // on clean data), so each sensor's noise is taken relative to its own range over the cycle
  // (max - min), and erratic is that relative noise over erratic_ratio times the neighbours'
  // median, with at least erratic_min_n of noise (below it no reading is disturbed).
  static constexpr double erratic_ratio = 2.5;
  static constexpr double erratic_min_n = 1.0;
  static constexpr double min_range_n = 1.0;  // the range a relative noise is taken against, at least
  // Swapped, judged per pair of mirror sensors (l_k, r_k) over blocks of swap_block_s of samples in
  // which both feet are stepping (stepping(): a foot lifted from a stance, swing and stance no
  // longer than a stride's; sitting, lying, insoles off and standing give no samples, as their
  // readings are the sensors' noise and correlate at random): a sound sensor goes with its own
  // foot's other four, so corr(l_k, left four) + corr(r_k, right four) exceeds the same with the
  // feet exchanged; with the two channels swapped it is the other way round. A block votes
  // swapped when the exchanged sum is above the straight one by swap_margin, each of the two
  // sensors on its own reads more like the other foot than its own and goes with it (a positive
  // correlation), and the margin is at least the other pairs' last (one swapped pair disturbs the
  // others' four: the best-fitting pair is the swap); declared and cleared as the cycles' verdicts
  // are (5 of the last 6 blocks: at least 15 s of stepping). So one swapped pair at a time is found.
  // Not the heel: its load is out of phase with its own forefoot (heel strike while the other foot
  // pushes off), and on the gaitpdb-ga insole, whose heel sensor loads at heel strike only, a sound
  // heel goes with the other foot's four (docs/classifiers.md).
  static constexpr double swap_block_s = 3.0;
  static constexpr double swap_margin = 0.5;
  static constexpr std::size_t swap_pairs = 4;  // toe, 1st and 5th metatarsal, cuboid
  static constexpr int window = 6, declare_of = 5, clear_of = 1;

  // `full_scale_n`: per sensor, the force its ADC's full scale reads as (calibration::to_newtons
  // of 4094); a reading at 0.98 of it or above is saturated. REQUIRES: fs_hz > 0.
  sensor_fault_detector(const force_array& full_scale_n, double fs_hz);

  // The next sample's calibrated forces (N, before any zero is taken off). Returns true when a
  // sensor's fault state changed with it.
  bool push(const force_array& force_n);
  // A gap: the cycles in progress are dropped; the verdicts so far are kept.
  void reset();
  // Puts back faults found before (a restart): each as if its whole window had found it, so that
  // clearing it takes the same evidence as after a live declaration. Before the first sample.
  void restore(const sensor_fault_array& f);

  const sensor_fault_array& faults() const { return faults_; }

 private:
  struct cycle {  // one sensor's view of one swing-to-swing cycle of the rest of its foot
    bool in_stance = false, seen_swing = false;
    bool after_stance = false;  // the cycle began with a stance ending (not after a gap or a long rest)
    std::size_t swing_n = 0, stance_n = 0;
    double rest_peak_n = 0, max_n = 0, min_n = 0, rough_n = 0;
    double rest_rough_n[4] = {0, 0, 0, 0}, rest_max_n[4] = {0, 0, 0, 0}, rest_min_n[4] = {0, 0, 0, 0};
    std::size_t samples = 0, at_full_scale = 0, rough_samples = 0;
  };
  sensor_fault verdict(const cycle& c) const;
  bool record(std::size_t k, sensor_fault v);

  force_array full_scale_n_;
  double fs_hz_;
  std::array<cycle, sensor_count> cycle_{};
  std::array<double, sensor_count> peak_ema_n_{};  // recent stance peak of the rest of the foot
  // The last `window` verdicts of one sensor (its cycles) or one pair (its blocks), the oldest
  // overwritten first.
  template <class T>
  struct last_verdicts {
    std::array<T, window> v{};
    int n = 0, next = 0;
    void add(T x) {
      v[static_cast<std::size_t>(next)] = x;
      next = (next + 1) % window;
      n = std::min(n + 1, window);
    }
    // Every slot x, counted as a whole window of verdicts when `full`, else as none (restore).
    void fill(T x, bool full) {
      v.fill(x);
      n = full ? window : 0;
      next = 0;
    }
    std::span<const T> counted() const { return {v.data(), static_cast<std::size_t>(n)}; }
  };
  std::array<last_verdicts<sensor_fault>, sensor_count> recent_{};
  struct pair_sums {  // correlations of l_k and r_k with each foot's four others (the mirror left out)
    double n = 0, sl = 0, sll = 0, sr = 0, srr = 0;  // l_k, r_k
    double sL = 0, sLL = 0, sR = 0, sRR = 0;         // left four, right four
    double slL = 0, slR = 0, srL = 0, srR = 0;
  };
  bool judge_pair(std::size_t p);  // a block has ended: its vote on pair p; true if a fault changed
  bool compose(std::size_t k);     // faults_[k] from both kinds of evidence; true if it changed
  // Whether sensor k's foot is stepping: its cycle under way began at the end of a stance (a foot
  // lifted, not a foot that has been light for long), and its swing and stance are no longer than
  // a stride's.
  bool stepping(std::size_t k) const;
  std::array<pair_sums, swap_pairs> pair_{};
  std::array<last_verdicts<bool>, swap_pairs> swap_recent_{};
  std::array<double, swap_pairs> last_margin_{};  // exchanged - straight of each pair's last block
  std::array<bool, sensors_per_foot> swapped_{};
  sensor_fault_array cycle_faults_{};  // from the cycles; faults_ adds the swaps
  sensor_fault_array faults_{};
  force_array prev_{}, prev2_{};
  int have_prev_ = 0;  // 0, 1 or 2 samples before this one (prev_, prev2_)
};

}  // namespace insoled::core
