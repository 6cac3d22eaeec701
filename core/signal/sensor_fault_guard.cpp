#include "core/signal/sensor_fault_guard.hpp"

#include <algorithm>
#include <cmath>

namespace insoled::core {

namespace {

// The other four sensors of k's foot, in sensor order.
void rest_of(const force_array& f, std::size_t k, double (&out)[4]) {
  const std::size_t first = k / sensors_per_foot * sensors_per_foot;
  int j = 0;
  for (std::size_t o = first; o < first + sensors_per_foot; ++o)
    if (o != k) out[j++] = f[o];
}

constexpr double fit_min_samples = 100;         // a fit is used after this many loaded samples (1 s at 100 Hz)
constexpr std::size_t never_lifted = 1u << 30;  // since_lift_n_ before the first lift (and its ceiling)

}  // namespace

bool sensor_fault_guard::replaced(sensor_fault f) {
  return f == sensor_fault::dead || f == sensor_fault::stuck || f == sensor_fault::saturated ||
         f == sensor_fault::swapped;
}

sensor_fault_guard::sensor_fault_guard(const force_array& full_scale_n, double fs_hz, bool substitute)
    : detector_(full_scale_n, fs_hz),
      substitute_(substitute),
      hold_n_(static_cast<std::size_t>(std::lround(stepping_hold_s * fs_hz))),
      standing_fit_min_n_(static_cast<std::size_t>(std::lround(standing_fit_min_s * fs_hz))),
      smooth_alpha_(1 / (1 + erratic_smooth_s * fs_hz)),
      since_lift_n_(never_lifted) {}

double sensor_fault_guard::estimate(const fit& f, const double (&rest)[4]) const {
  double sum = 0;
  for (double r : rest) sum += r;
  if (f.samples < fit_min_samples) return 0.25 * sum;  // no fit yet
  // Solve (rr + ridge * trace/4 * I) w = rx by Gaussian elimination with partial pivoting.
  double a[4][5];
  double trace = 0;
  for (int i = 0; i < 4; ++i) trace += f.rr[i][i];
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) a[i][j] = f.rr[i][j] + (i == j ? ridge * trace / 4 + 1e-9 : 0);
    a[i][4] = f.rx[i];
  }
  for (int c = 0; c < 4; ++c) {
    int p = c;
    for (int r = c + 1; r < 4; ++r)
      if (std::abs(a[r][c]) > std::abs(a[p][c])) p = r;
    if (p != c)
      for (int j = 0; j < 5; ++j) std::swap(a[c][j], a[p][j]);
    for (int r = c + 1; r < 4; ++r) {
      const double m = a[r][c] / a[c][c];
      for (int j = c; j < 5; ++j) a[r][j] -= m * a[c][j];
    }
  }
  double w[4];
  for (int i = 3; i >= 0; --i) {
    double s = a[i][4];
    for (int j = i + 1; j < 4; ++j) s -= a[i][j] * w[j];
    w[i] = s / a[i][i];
  }
  double x = 0;
  for (int i = 0; i < 4; ++i) x += w[i] * rest[i];
  return std::isfinite(x) ? std::clamp(x, 0.0, sum) : 0.25 * sum;
}

bool sensor_fault_guard::apply(force_array& force_n) {
  const bool changed = detector_.push(force_n);  // the readings as they come: a swap stays in view
  if (!substitute_) return changed;
  sensor_fault_array faults = detector_.faults();
  // A sensor and its mirror both swapped: the two channels are exchanged back, and both are sound
  // readings again (a lone swapped sensor, its mirror not declared, is estimated like a dead one).
  for (std::size_t k = 0; k < sensors_per_foot; ++k) {
    const std::size_t mirror = k + sensors_per_foot;
    if (faults[k] == sensor_fault::swapped && faults[mirror] == sensor_fault::swapped) {
      std::swap(force_n[k], force_n[mirror]);
      faults[k] = faults[mirror] = sensor_fault::none;
    }
  }
  const auto foot_sound = [&](std::size_t k) {
    const std::size_t first = k / sensors_per_foot * sensors_per_foot;
    for (std::size_t o = first; o < first + sensors_per_foot; ++o)
      if (replaced(faults[o])) return false;
    return true;
  };
  // The regime: a foot lifted when its sensors (those sound on both feet) carry less than
  // lift_share of the same sensors of the other foot, the other carrying a load.
  {
    double foot[2] = {0, 0};
    for (std::size_t k = 0; k < sensors_per_foot; ++k) {
      const std::size_t mirror = k + sensors_per_foot;
      if (replaced(faults[k]) || replaced(faults[mirror])) continue;
      foot[0] += force_n[k];
      foot[1] += force_n[mirror];
    }
    const double hi = std::max(foot[0], foot[1]);
    if (hi > loaded_rest_n && std::min(foot[0], foot[1]) < lift_share * hi)
      since_lift_n_ = 0;
    else if (since_lift_n_ < never_lifted)
      ++since_lift_n_;
  }
  const int regime = since_lift_n_ < hold_n_ ? 1 : 0;  // 1 stepping, 0 standing
  // Learn the regime's fits on the feet whose sensors are all sound (an erratic one included).
  const bool sound[2] = {foot_sound(0), foot_sound(sensors_per_foot)};
  for (std::size_t k = 0; k < sensor_count; ++k) {
    if (!sound[k / sensors_per_foot]) continue;
    double rest[4];
    rest_of(force_n, k, rest);
    if (rest[0] + rest[1] + rest[2] + rest[3] <= loaded_rest_n) continue;
    auto& f = fits_[regime][k];
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) f.rr[i][j] = f.rr[i][j] * (1 - fit_decay) + rest[i] * rest[j];
      f.rx[i] = f.rx[i] * (1 - fit_decay) + rest[i] * force_n[k];
    }
    f.samples = std::min(f.samples + 1, 1e9);
  }
  const auto& standing = fits_[0];
  const auto standing_ready = [&](std::size_t m) {
    return standing[m].samples >= static_cast<double>(standing_fit_min_n_);
  };
  force_array out = force_n;
  for (std::size_t k = 0; k < sensor_count; ++k) {
    const bool erratic = faults[k] == sensor_fault::erratic;
    if (!erratic) erratic_slow_n_[k] = 0;
    if (!replaced(faults[k]) && !erratic) continue;
    const std::size_t mirror = (k + sensors_per_foot) % sensor_count;
    // The regime's fits when the mirror's is ready, else the other regime's.
    const bool use_standing = regime == 0 ? standing_ready(mirror) : fits_[1][mirror].samples < fit_min_samples;
    const auto& fits = use_standing ? fits_[0] : fits_[1];
    const bool mirror_usable = sound[mirror / sensors_per_foot] || fits[k].samples < fit_min_samples;
    const std::size_t from = mirror_usable ? mirror : k;
    double rest[4];
    rest_of(force_n, k, rest);
    double x = estimate(fits[from], rest);
    if (!use_standing && standing_ready(mirror)) x = std::max(x, stepping_floor * estimate(standing[from], rest));
    if (erratic) {
      erratic_slow_n_[k] += smooth_alpha_ * (force_n[k] - x - erratic_slow_n_[k]);
      x = std::max(0.0, x + erratic_slow_n_[k]);
    }
    out[k] = x;
  }
  force_n = out;
  return changed;
}

}  // namespace insoled::core
