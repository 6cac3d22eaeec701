#include "core/wire/clock_mapper.hpp"

#include <cmath>
#include <cstdint>
#include <random>

#include <gtest/gtest.h>

using insoled::core::clock_mapper;

namespace {

// A synthetic insole: its crystal runs `ppm` fast, its clock starts at `start_ms`, and each sample
// reaches the host 2-30 ms after it was taken, with a 400 ms Bluetooth stall every 5 minutes.
struct drifting_device {
  double ppm = 80;
  std::uint32_t start_ms = 0;
  double host_start_s = 1.7e9;
  std::mt19937 rng{7};
  std::uniform_real_distribution<double> latency_s{0.002, 0.030};

  // Sample k, taken at true host time true_s: its device stamp and its arrival.
  std::uint32_t device_ms(double true_s) const {
    const double device_s = (true_s - host_start_s) * (1 + ppm * 1e-6);
    return start_ms + static_cast<std::uint32_t>(std::llround(device_s * 1000));
  }
  double arrival_s(double true_s) {
    const double since = true_s - host_start_s;
    const double stall = std::fmod(since, 300.0) < 0.4 ? 0.4 - std::fmod(since, 300.0) : 0;
    return true_s + latency_s(rng) + stall;
  }
};

// Maps samples first_k .. first_k + count - 1 of `dev`; checks that time stamps strictly increase
// (from `previous` on) and returns the worst error from sample `warmup` on. Updates `previous`.
double worst_error(clock_mapper& m, drifting_device& dev, int count, int warmup, double& previous) {
  double worst = 0;
  for (int k = 0; k < count; ++k) {
    const double true_s = dev.host_start_s + k * 0.01;
    const double t = m.map(dev.device_ms(true_s), dev.arrival_s(true_s));
    EXPECT_GT(t, previous) << "sample " << k;
    previous = t;
    if (k >= warmup) worst = std::max(worst, std::abs(t - true_s));
  }
  return worst;
}

}  // namespace

TEST(clock_mapper, stays_within_10_ms_over_an_hour_of_drift_and_a_clock_wrap) {
  drifting_device dev;
  dev.start_ms = 0xFFFFFFFFu - 120000;  // wraps two minutes in
  clock_mapper m;
  double previous = -1;
  EXPECT_LT(worst_error(m, dev, 360000, 6000, previous), 0.010);
  EXPECT_NEAR(m.drift(), -80e-6 / (1 + 80e-6), 5e-6);
}

TEST(clock_mapper, reanchors_after_a_device_restart_and_stays_monotonic) {
  drifting_device dev;
  clock_mapper m;
  double previous = -1;
  worst_error(m, dev, 60000, 0, previous);
  // The link is down 20 s; the insole restarts and its clock begins again at 0.
  m.link_restarted();
  dev.host_start_s += 620;
  EXPECT_LT(worst_error(m, dev, 6000, 100, previous), 0.010);
}

TEST(clock_mapper, reanchors_when_the_device_clock_jumps_without_a_reconnect) {
  clock_mapper m;
  const double host0 = 1000;
  double t = 0;
  for (int k = 0; k < 500; ++k) t = m.map(static_cast<std::uint32_t>(k * 10), host0 + k * 0.01 + 0.002);
  // Backwards (device restarted) and then far forwards: both re-anchor instead of bending time.
  const double after_back = m.map(5, host0 + 5.002);
  EXPECT_GT(after_back, t);
  EXPECT_NEAR(after_back, host0 + 5.002, 1e-3);
  const double after_jump = m.map(100000, host0 + 5.012);
  EXPECT_NEAR(after_jump, host0 + 5.012, 1e-3);
}
