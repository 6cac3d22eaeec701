#pragma once
// The simulator as a source of samples: a wearer doing what a scenario says, measured by an
// insole, one sample per call. Pure and deterministic for a seed; no clock (the caller paces it),
// O(1) memory however long it runs. This is what the daemon's simulated source and the
// `insoled simulate` commands pull from.

#include <cstdint>
#include <memory>

#include "core/recording/recording.hpp"
#include "core/sim/sim_activity.hpp"
#include "core/sim/sim_body.hpp"
#include "core/sim/sim_measurement.hpp"
#include "core/sim/sim_wearer.hpp"

namespace insoled::core {

struct sim_sample {
  std::uint64_t index = 0;                        // 0, 1, 2, ... (sample number since the start)
  double t_s = 0;                                 // index / fs_hz
  adc_array adc{};                                // what the insole sends
  force_array force_n{};                          // adc read back through the calibration (what a recording holds)
  force_array true_force_n{};                     // the load on the sites before the sensors
  std::int8_t state = 0;                          // reference label: 0 standing, 1 walking, 2 off feet
  int heel_strikes = 0;                           // steps in this sample
  std::array<bool, 2> swing{false, false};        // [left, right] foot in swing, by the gait model
  activity_kind activity = activity_kind::stand;  // what the wearer is doing
};

// The sample as a recording row: forces rounded to 0.01 N as in the real recordings (the ADC's
// own steps are finer than that only below about 2 N).
recorded_sample to_recorded(const sim_sample& s);

// Not thread-safe; one instance per stream.
class simulator {
 public:
  // Samples until the plan is over, or limit_samples when that is not 0 (a day of H hours:
  // H * 3600 * fs_hz). REQUIRES: plan != nullptr, fs_hz > 0.
  simulator(wearer w, std::unique_ptr<activity_source> plan, measurement_params m, std::uint64_t seed,
            double fs_hz = 100, std::uint64_t limit_samples = 0);
  simulator(const simulator&) = delete;
  simulator& operator=(const simulator&) = delete;

  // True when the scenario is over (an endless scenario never is).
  bool done() const { return done_; }

  // The next sample. REQUIRES: !done(). The reference is valid until the next call.
  const sim_sample& next();

  const wearer& subject() const { return *wearer_; }
  double fs_hz() const { return fs_hz_; }
  // The header a recording of this simulation carries (subject, group, height, fs).
  recording_header header() const;

 private:
  void advance_activity();

  std::unique_ptr<wearer> wearer_;  // stable address: the models keep pointers to it
  std::unique_ptr<activity_source> plan_;
  seeded_rng rng_;
  double fs_hz_;
  std::uint64_t limit_samples_;
  body_model body_;
  measurement measurement_;
  sim_sample sample_{};
  std::uint64_t index_ = 0;
  bool done_ = false;
};

}  // namespace insoled::core
