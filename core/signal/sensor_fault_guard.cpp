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

}  // namespace

bool sensor_fault_guard::replaced(sensor_fault f) {
  return f == sensor_fault::dead || f == sensor_fault::stuck || f == sensor_fault::saturated ||
         f == sensor_fault::swapped;
}

sensor_fault_guard::sensor_fault_guard(const force_array& full_scale_n, double fs_hz, bool substitute)
    : detector_(full_scale_n, fs_hz), substitute_(substitute) {}

double sensor_fault_guard::estimate(const fit& f, const double (&rest)[4]) const {
  double sum = 0;
  for (double r : rest) sum += r;
  if (f.samples < 100) return 0.25 * sum;  // no fit yet (1 s of load)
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
  // Learn the fits on the feet whose sensors are all sound.
  const bool sound[2] = {foot_sound(0), foot_sound(sensors_per_foot)};
  for (std::size_t k = 0; k < sensor_count; ++k) {
    if (!sound[k / sensors_per_foot]) continue;
    double rest[4];
    rest_of(force_n, k, rest);
    if (rest[0] + rest[1] + rest[2] + rest[3] <= loaded_rest_n) continue;
    auto& f = fits_[k];
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) f.rr[i][j] = f.rr[i][j] * (1 - fit_decay) + rest[i] * rest[j];
      f.rx[i] = f.rx[i] * (1 - fit_decay) + rest[i] * force_n[k];
    }
    f.samples = std::min(f.samples + 1, 1e9);
  }
  force_array out = force_n;
  for (std::size_t k = 0; k < sensor_count; ++k) {
    if (!replaced(faults[k])) continue;
    const std::size_t mirror = (k + sensors_per_foot) % sensor_count;
    const bool mirror_usable = sound[mirror / sensors_per_foot] || fits_[k].samples < 100;
    double rest[4];
    rest_of(force_n, k, rest);
    out[k] = estimate(fits_[mirror_usable ? mirror : k], rest);
  }
  force_n = out;
  return changed;
}

}  // namespace insoled::core
