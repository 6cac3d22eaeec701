#pragma once
// A synthetic day of classified samples at 100 Hz for benchmarks: off-feet, standing and walking
// segments of random lengths, a regular gait while walking, 0.5 % classifier flicker and a few
// link holes. Generated on the fly (8.64 million samples would not fit in cache as a vector).

#include <cstdint>

#include "core/classify/classified_sample.hpp"

namespace insoled::bench {

class simulated_day {
 public:
  explicit simulated_day(double t0_s, std::uint64_t seed = 42) : t0_s_(t0_s), rng_(seed) { next_segment(); }

  static constexpr long samples_per_day = 8'640'000;

  core::classified_sample next() {
    if (left_ == 0) next_segment();
    --left_;
    core::classified_sample s;
    s.t_s = t0_s_ + static_cast<double>(tick_++) * 0.01;
    if (hole_ticks_ > 0 && left_ == hole_at_) {  // a link hole inside this segment
      tick_ += hole_ticks_;
      s.gap_before = true;
    }
    s.st = seg_state_;
    if (uniform() < 0.005) s.st = static_cast<core::state>((static_cast<int>(seg_state_) + 1) % 3);
    s.confidence = 0.9;
    s.grf_th_l_n = s.grf_th_r_n = 20;
    const bool walking = seg_state_ == core::state::walking;
    const double phase = static_cast<double>(tick_ % 100) / 100.0;
    const double phase_r = phase < 0.5 ? phase + 0.5 : phase - 0.5;
    s.grf_l_n = seg_state_ == core::state::off_feet ? 1 : (walking && phase < 0.4 ? 5 : 60);
    s.grf_r_n = seg_state_ == core::state::off_feet ? 1 : (walking && phase_r < 0.4 ? 5 : 60);
    return s;
  }

 private:
  double uniform() {
    rng_ = rng_ * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(rng_ >> 11) * (1.0 / 9007199254740992.0);
  }
  void next_segment() {
    const double u = uniform();
    seg_state_ = u < 0.2 ? core::state::off_feet : u < 0.6 ? core::state::standing : core::state::walking;
    // Home days are mostly short bouts: walks of 3-20 s (70 %) or up to 10 min, standing up to
    // 3 min, off feet 30 s to 40 min.
    double len_s = 0;
    if (seg_state_ == core::state::walking)
      len_s = uniform() < 0.7 ? 3 + 17 * uniform() : 20 + 580 * uniform();
    else if (seg_state_ == core::state::standing)
      len_s = 3 + 177 * uniform();
    else
      len_s = 30 + 2370 * uniform();
    left_ = static_cast<long>(len_s * 100);
    hole_ticks_ = uniform() < 0.05 ? static_cast<long>(uniform() * 1000) : 0;  // up to 10 s
    hole_at_ = left_ / 2;
  }

  double t0_s_;
  std::uint64_t rng_;
  std::uint64_t tick_ = 0;
  core::state seg_state_ = core::state::standing;
  long left_ = 0;
  long hole_ticks_ = 0;
  long hole_at_ = 0;
};

}  // namespace insoled::bench
