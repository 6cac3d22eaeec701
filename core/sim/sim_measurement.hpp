#pragma once
// The insole as a measuring device: unit-to-unit gain, sensor noise, the insole's own pressure
// resolution and dead band, held readings on Bluetooth dropouts, the FSR's limited range, and the
// ADC with the divider curve of PROTOCOL.md section 4 (forces go to counts and back through
// calibration::to_adc / to_newtons, so quantisation and saturation are those of the real chain).

#include <optional>

#include "core/base/seeded_rng.hpp"
#include "core/insole/calibration.hpp"
#include "core/sim/sim_wearer.hpp"

namespace insoled::core {

struct measurement_params {
  double noise_sd_n = 0.015;  // white noise per sensor (N)
  double noise_rel = 0.002;   // load-proportional noise, sd as a fraction of the load
  double noise_knee_n = 0;    // below this load the white noise fades out (an unloaded
                              // pressure cell reads 0); 0 = white noise at every load
  double quantum_n = 0;       // the insole's own force resolution (N); 0 = none
  double dead_band_n = 0;     // readings below this read 0 (N)
  double hold_per_s = 0;      // rate of per-foot dropouts that repeat the last reading
  double hold_mean_s = 0.05;  // mean length of such a dropout
  double saturation_n = 120;  // FSR full scale: force soft-limited to this (N)
  // > 0: an insole that reads low during the first strides of every walk (in early strides the
  // load sits under the midfoot and between the five sensors): from the first foot-off the
  // sensors read less, most from 0.4 s to 2 s, back to normal by 3.5 s, so deep that the force sum
  // averaged over 1 s dips to about this share of quiet standing (0.4: 40 %). 0 = off.
  double initiation_dip_share = 0;
  calibration cal;  // counts <-> newtons
};

// The paper's rig as seen in the real gaitpdb recordings: quiet-standing COP_W mode of some tens
// of deg/s (paper Table 2: 38-39 deg/s).
measurement_params clean_insole();
// A consumer pressure insole like the real Moticon recordings: noise of about 1 N per site, coarse
// steps, a dead band and held readings; quiet-standing COP_W of well over 1000 deg/s.
measurement_params noisy_insole();

// Not thread-safe.
class measurement {
 public:
  // REQUIRES: fs_hz > 0.
  measurement(const wearer& w, measurement_params p, seeded_rng rng, double fs_hz = 100);

  // True site loads (N) in; ADC counts and the calibrated forces they read back as out.
  // `walk_s`: seconds since the first foot-off of the walk in progress (negative before it;
  // nullopt when not walking), for initiation_dip_share.
  void measure(const force_array& true_n, adc_array& adc, force_array& read_n,
               std::optional<double> walk_s = std::nullopt);

  // The share the sensors read at `walk_s` (initiation_dip_share; 1 when off).
  double initiation_gain(std::optional<double> walk_s) const;

  const measurement_params& params() const { return p_; }

 private:
  std::array<double, sensor_count> gain_{};
  measurement_params p_;
  seeded_rng rng_;
  std::array<int, 2> hold_left_{0, 0};  // samples still to hold, per foot
  adc_array last_adc_{};
  double dt_s_ = 0.01;
};

}  // namespace insoled::core
