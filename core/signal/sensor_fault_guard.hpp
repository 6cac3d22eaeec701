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
// Not thread-safe; one per stream. O(1) per sample (a 4 x 4 solve per faulty sensor).

#include <array>

#include "core/insole/sensor_layout.hpp"
#include "core/signal/sensor_faults.hpp"

namespace insoled::core {

class sensor_fault_guard {
 public:
  static constexpr double loaded_rest_n = 5;  // a sample teaches the fits when its rest carries more
  static constexpr double fit_decay = 1e-3;   // per loaded sample: a memory of about 10 s of load
  static constexpr double ridge = 1e-3;       // relative ridge term: a fit of collinear sensors stays bounded

  // As sensor_fault_detector's. `substitute` false: detection only, readings left as they are.
  sensor_fault_guard(const force_array& full_scale_n, double fs_hz, bool substitute = true);

  // Judges `force_n` (calibrated, before any zero is taken off) and replaces the readings of the
  // sensors with a fault declared. Returns true when a sensor's fault state changed with it.
  bool apply(force_array& force_n);
  void reset() { detector_.reset(); }  // a gap (the fits are kept: they are the wearer's)
  void restore(const sensor_fault_array& f) { detector_.restore(f); }
  const sensor_fault_array& faults() const { return detector_.faults(); }

  // Whether a sensor with fault `f` has its reading replaced: dead, stuck, saturated and swapped (a
  // reading that says nothing about its own foot; a swapped pair is exchanged back instead). Not
  // erratic: its reading still follows the load, and the classifier was measured to hold up
  // through 2 N of noise better than through the estimate (docs/classifiers.md).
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
  std::array<fit, sensor_count> fits_{};
};

}  // namespace insoled::core
