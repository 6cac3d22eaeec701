#pragma once
// One classified sample, the input of the episode builder (METHOD.md section 5).

#include <cstdint>

#include "core/recording/recording.hpp"

namespace insoled::core {

// What the real-time pipeline decided for one sample, plus what step detection needs.
struct classified_sample {
  double t_s = 0;                    // host time, seconds since the Unix epoch (UTC)
  state st = state::standing;        // PROTOCOL.md section 6
  double confidence = 1;             // probability of `st`, 0..1
  bool gap_before = false;           // samples were lost or the link was down before this one
  double grf_l_n = 0;                // left foot's force sum GRF_L
  double grf_r_n = 0;                // right foot's force sum GRF_R
  double grf_th_l_n = 0;             // left foot's GRF_TH (METHOD.md eq. 14); <= 0: no step detection
  double grf_th_r_n = 0;             // right foot's GRF_TH
  std::uint16_t faulty_sensors = 0;  // bit k: sensor k had a fault declared (core/signal/sensor_faults.hpp)
};

}  // namespace insoled::core
