#pragma once
// Episodes (bouts) and data gaps: what the episode builder emits and the store keeps.

#include <cstdint>
#include <optional>
#include <string>

#include "core/base/written_resolution.hpp"
#include "core/recording/recording.hpp"

namespace insoled::core {

// A cleaned run of one state. Times are seconds since the Unix epoch (UTC); the episode covers
// [start_t_s, end_t_s), data holes inside included (gap_s of it has no samples). The builder
// writes times and gap_s at 1 ms and the confidence at 4 places; the derived values below are
// rounded likewise (core/base/written_resolution.hpp).
struct episode {
  state st = state::standing;
  double start_t_s = 0;
  double end_t_s = 0;
  long steps = 0;              // heel strikes of both feet inside the episode
  std::string classifier;      // name of the classifier that decided ("ann", "tam", ...)
  double mean_confidence = 0;  // mean of the samples' confidence, 0..1
  double gap_s = 0;            // seconds without samples inside [start_t_s, end_t_s)
  bool cut_short = false;      // its end is not an observed change of state: a long data gap,
                               // the end of the stream, a stop or a crash ended it
  // Data quality: bit k set when sensor k (PROTOCOL.md section 1 order) had a fault declared
  // (core/signal/sensor_faults.hpp) on any sample of the episode; 0: every sensor was sound.
  std::uint16_t faulty_sensors = 0;

  double duration_s() const { return round_to_ms(end_t_s - start_t_s); }
  double covered_s() const { return round_to_ms(duration_s() - gap_s); }  // seconds with samples
  // Steps per minute over the covered time, to 0.01; 0 when nothing is covered.
  double cadence_spm() const {
    return covered_s() > 0 ? round_to_decimals(60.0 * static_cast<double>(steps) / covered_s(), cadence_decimals) : 0.0;
  }
};

// A stretch with no samples: [start_t_s, end_t_s), seconds since the Unix epoch (UTC), at 1 ms.
struct gap {
  double start_t_s = 0;
  double end_t_s = 0;
  double duration_s() const { return round_to_ms(end_t_s - start_t_s); }
};

// What one call of the episode builder produced. When both are set, `closed` ends no later than
// `hole` starts or `hole` lies inside `closed`; store both.
struct builder_step {
  std::optional<episode> closed;
  std::optional<gap> hole;
};

}  // namespace insoled::core
