#pragma once
// Faults of a Bluetooth serial link, for the simulated stream: lost samples (gaps in seq), bursts
// of garbled bytes between frames, frames with corrupted bytes, the link going silent for a while,
// and a device clock that runs fast or slow.
//
// SPEC syntax (the --faults option of `insoled simulate stream`): "none", a preset, or a comma
// separated list of KEY=VALUE, each optional:
//   drop=P            each sample is lost with probability P (0..1): a gap in seq
//   garble=P          each sent frame has 1-3 of its bytes changed with probability P (bad CRC)
//   burst=P[:N]       before each sent frame, with probability P, 1..N random bytes (N default 16)
//   silence=E:D       on average every E seconds the link goes silent for D seconds (samples lost)
//   drift=PPM         the device clock (t_ms) runs fast (+) or slow (-) by PPM parts per million
// Presets: "bluetooth" = drop=0.002,garble=0.0005,burst=0.0005:16,silence=600:3,drift=40
//          "harsh"     = drop=0.02,garble=0.005,burst=0.005:32,silence=60:2,drift=-150

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/base/seeded_rng.hpp"

namespace insoled::core {

struct link_fault_spec {
  double drop_p = 0;
  double garble_p = 0;
  double burst_p = 0;
  int burst_max_bytes = 16;
  double silence_every_s = 0;  // 0 = never
  double silence_s = 0;
  double drift_ppm = 0;
  bool any() const { return drop_p > 0 || garble_p > 0 || burst_p > 0 || silence_every_s > 0 || drift_ppm != 0; }
};

// Parses SPEC; on failure returns std::nullopt and says why in *error (one line).
std::optional<link_fault_spec> parse_link_fault_spec(std::string_view spec, std::string* error);

// What happens to one sample on the link. Not thread-safe; deterministic for a seed.
class link_faults {
 public:
  link_faults(const link_fault_spec& spec, std::uint64_t seed);

  // Whether the sample at t_s (seconds since the start) reaches the link at all.
  bool delivered(double t_s);
  // The device clock at t_s, with drift, in ms since power-on (wraps at 2^32).
  std::uint32_t device_t_ms(double t_s) const;
  // Random bytes to send before the next frame (usually none).
  std::string burst();
  // Corrupts 1-3 bytes of a frame about to be sent, with probability garble_p.
  void garble(std::string& frame);

 private:
  link_fault_spec spec_;
  seeded_rng rng_;
  double silent_until_s_ = -1;
  double last_t_s_ = 0;
};

}  // namespace insoled::core
