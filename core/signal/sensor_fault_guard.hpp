#pragma once
// Classifying through one faulty sensor (docs/classifiers.md, "Issue 13", part 4): the sensor-fault
// detector (sensor_faults.hpp) judges every sample's readings as they come. A sensor and its mirror
// on the other foot both declared swapped are exchanged back. Each other sensor declared dead,
// stuck, saturated or swapped has its reading replaced, for the factors only, by an estimate from
// the other four sensors of its foot: a linear fit (least squares, no constant) of its mirror
// sensor on the other foot against that foot's other four, learnt live from the loaded samples of
// the last 10 s or so (both feet load alike, so the fit carries over; with the mirror faulty too,
// the sensor's own fit from before its fault; before any fit, a quarter of the rest's sum).
//
// Two fits per sensor, one per regime, because a foot's sites share its load differently in the
// two: stepping (a foot was lifted, its sound sensors below lift_share of the other foot's same
// sensors, within the last stepping_hold_s) and standing (no foot lifted for longer). In walking
// the heel carries the load at heel strike, while the forefoot does not, and nothing at push-off,
// while the forefoot carries it all, so its stepping fit weighs the forefoot negatively and reads a
// flat foot as a heel off the ground (0 N where a standing heel carries 10-20 N); the standing fit
// is the foot's share at rest. The standing fit is used once it has learnt from standing_fit_min_s
// of standing (before, the stepping fit); while stepping, an estimate is at least stepping_floor
// times the standing fit's, as the last steps into a stand and the first out of it are taken on a
// flat foot and are labelled standing.
//
// An erratic sensor (noise far above its neighbours') keeps its own slow reading and takes its
// fast part from the estimate: estimate + low-pass(reading - estimate), with the low-pass's time
// constant erratic_smooth_s (a complementary filter; the reading's level stays the sensor's own).
//
// With no fault declared the readings are left exactly as they are.
//
// Not thread-safe; one per stream. O(1) per sample (with a sensor faulty, up to two 4 x 4 solves
// for it).

#include <array>

#include "core/insole/sensor_layout.hpp"
#include "core/signal/sensor_faults.hpp"

namespace insoled::core {

class sensor_fault_guard {
 public:
  static constexpr double loaded_rest_n = 5;         // a sample teaches the fits when its rest carries more
  static constexpr double fit_decay = 1e-3;          // per loaded sample: a memory of about 10 s of load
  static constexpr double ridge = 1e-3;              // relative ridge term: a fit of collinear sensors stays bounded
  static constexpr double lift_share = 0.25;         // a foot below this share of the other's: lifted
  static constexpr double stepping_hold_s = 0.6;     // stepping while a foot was lifted this recently
  static constexpr double standing_fit_min_s = 3.0;  // the standing fit is used after this much standing
  static constexpr double stepping_floor = 0.3;      // while stepping, at least this share of the standing fit's
  static constexpr double erratic_smooth_s = 0.04;   // time constant of an erratic sensor's own slow reading

  // As sensor_fault_detector's. `substitute` false: detection only, readings left as they are.
  sensor_fault_guard(const force_array& full_scale_n, double fs_hz, bool substitute = true);

  // Judges `force_n` (calibrated, before any zero is taken off) and replaces the readings of the
  // sensors with a fault declared. Returns true when a sensor's fault state changed with it.
  bool apply(force_array& force_n);
  void reset() { detector_.reset(); }  // a gap (the fits are kept: they are the wearer's)
  void restore(const sensor_fault_array& f) { detector_.restore(f); }
  const sensor_fault_array& faults() const { return detector_.faults(); }

  // Whether a sensor with fault `f` has its reading replaced by the estimate: dead, stuck,
  // saturated and swapped (a reading that says nothing about its own foot; a swapped pair is
  // exchanged back instead). Not erratic: its reading still follows its load, and only its fast
  // part is taken from the estimate (above).
  static bool replaced(sensor_fault f);

 private:
  struct fit {  // decayed normal equations of one sensor against the other four of its foot
    std::array<std::array<double, 4>, 4> rr{};
    std::array<double, 4> rx{};
    double samples = 0;
  };
  double estimate(const fit& f, const double (&rest)[4]) const;

  sensor_fault_detector detector_;
  bool substitute_;
  std::array<std::array<fit, sensor_count>, 2> fits_{};  // [0] standing, [1] stepping; per sensor
  std::size_t hold_n_, standing_fit_min_n_;              // stepping_hold_s, standing_fit_min_s in samples
  double smooth_alpha_;                                  // the erratic low-pass's step, from erratic_smooth_s
  std::size_t since_lift_n_;                             // samples since a foot was last lifted
  force_array erratic_slow_n_{};                         // per erratic sensor: low-pass of reading - estimate
};

}  // namespace insoled::core
