#pragma once
// Builds classified-sample streams for tests: runs of a state at 100 Hz, walking with a regular
// gait (each foot: swing below GRF_TH, then stance), holes.

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/classify/classified_sample.hpp"
#include "core/daily/activity_record.hpp"

namespace insoled::test {

inline constexpr double grf_th_n = 20;

class episode_stream {
 public:
  explicit episode_stream(double t0_s = 1'780'000'000.0) : t0_s_(t0_s) {}

  // `seconds` of state st at 100 Hz. Walking: each foot in a 1 s gait cycle, swing of swing_s
  // (the right foot half a cycle later): two heel strikes per second.
  episode_stream& run(core::state st, double seconds, double swing_s = 0.4) {
    const long n = static_cast<long>(seconds * 100 + 0.5);
    for (long i = 0; i < n; ++i) {
      core::classified_sample s;
      s.t_s = now_t_s();
      s.st = st;
      if (flicker_ > 0 && uniform() < flicker_)
        s.st = static_cast<core::state>((static_cast<int>(st) + 1 + (uniform() < 0.5)) % 3);
      s.confidence = 0.9;
      s.gap_before = gap_next_;
      gap_next_ = false;
      s.grf_th_l_n = s.grf_th_r_n = grf_th_n;
      const double phase_l = walk_t_s_ - std::trunc(walk_t_s_);
      double phase_r = phase_l + 0.5;
      phase_r -= std::trunc(phase_r);
      const bool walking = st == core::state::walking;
      s.grf_l_n = walking && phase_l < swing_s ? 5 : 60;
      s.grf_r_n = walking && phase_r < swing_s ? 5 : 60;
      if (st == core::state::off_feet) s.grf_l_n = s.grf_r_n = 1;
      samples_.push_back(s);
      ++ticks_;
      if (walking) walk_t_s_ += 0.01;
    }
    return *this;
  }
  // No samples for `seconds`; the next sample is flagged gap_before.
  episode_stream& hole(double seconds) {
    ticks_ += static_cast<long>(seconds * 100 + 0.5);
    gap_next_ = true;
    return *this;
  }
  // From now on this share of samples is reported as another state (a noisy classifier); the
  // forces stay those of the true state.
  episode_stream& flicker(double share) {
    flicker_ = share;
    return *this;
  }
  // Uniform in [0, 1), deterministic.
  double uniform() {
    rng_ = rng_ * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(rng_ >> 11) * (1.0 / 9007199254740992.0);
  }
  const std::vector<core::classified_sample>& samples() const { return samples_; }
  // Samples sit on a 10 ms grid from t0_s (computed, not summed, so no rounding drift).
  double now_t_s() const { return t0_s_ + static_cast<double>(ticks_) * 0.01; }

 private:
  std::vector<core::classified_sample> samples_;
  double t0_s_;
  long ticks_ = 0;
  double walk_t_s_ = 0.05;
  bool gap_next_ = false;
  double flicker_ = 0;
  std::uint64_t rng_ = 6;
};

// Pushes every sample and finishes the stream (days summarized in UTC).
inline core::activity_record build(const std::vector<core::classified_sample>& samples,
                                   core::episode_rules rules = {}) {
  core::record_builder b(rules, "test");
  for (const auto& s : samples) b.push(s);
  return b.finish(core::time_zone::utc());
}

}  // namespace insoled::test
