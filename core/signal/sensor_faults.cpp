#include "core/signal/sensor_faults.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace insoled::core {

std::string_view fault_name(sensor_fault f) {
  switch (f) {
    case sensor_fault::none: return "none";
    case sensor_fault::dead: return "dead";
    case sensor_fault::stuck: return "stuck";
    case sensor_fault::saturated: return "saturated";
    case sensor_fault::erratic: return "erratic";
    case sensor_fault::swapped: return "swapped";
  }
  return "none";
}

std::uint16_t faulty_mask(const sensor_fault_array& f) {
  std::uint16_t m = 0;
  for (std::size_t k = 0; k < sensor_count; ++k)
    if (f[k] != sensor_fault::none) m = static_cast<std::uint16_t>(m | (1u << k));
  return m;
}

std::string faulty_names(std::uint16_t mask, std::string_view sep) {
  std::string out;
  for (std::size_t k = 0; k < sensor_count; ++k)
    if (mask & (1u << k)) {
      if (!out.empty()) out += sep;
      out += sensor_names[k];
    }
  return out;
}

sensor_fault_detector::sensor_fault_detector(const force_array& full_scale_n, double fs_hz)
    : full_scale_n_(full_scale_n), fs_hz_(fs_hz) {
  assert(fs_hz > 0);
  peak_ema_n_.fill(initial_peak_n);
}

void sensor_fault_detector::reset() {
  for (auto& c : cycle_) c = cycle{};
  for (auto& p : pair_) p = pair_sums{};
  have_prev_ = 0;
}

void sensor_fault_detector::restore(const sensor_fault_array& f) {
  faults_ = f;
  for (std::size_t k = 0; k < sensor_count; ++k) {
    cycle_faults_[k] = f[k] == sensor_fault::swapped ? sensor_fault::none : f[k];
    recent_[k].fill(cycle_faults_[k], cycle_faults_[k] != sensor_fault::none);
  }
  for (std::size_t p = 0; p < sensors_per_foot; ++p)
    swapped_[p] = f[p] == sensor_fault::swapped || f[p + sensors_per_foot] == sensor_fault::swapped;
  for (std::size_t p = 0; p < swap_pairs; ++p) swap_recent_[p].fill(swapped_[p], swapped_[p]);
}

bool sensor_fault_detector::stepping(std::size_t k) const {
  const auto& c = cycle_[k];
  const auto samples = [this](double s) { return static_cast<std::size_t>(s * fs_hz_); };
  return c.after_stance && c.swing_n <= samples(max_swing_s) && c.stance_n <= samples(max_stance_s);
}

bool sensor_fault_detector::compose(std::size_t k) {
  sensor_fault now = cycle_faults_[k];
  if (now == sensor_fault::none && swapped_[k % sensors_per_foot]) now = sensor_fault::swapped;
  const bool changed = now != faults_[k];
  faults_[k] = now;
  return changed;
}

bool sensor_fault_detector::judge_pair(std::size_t p) {
  auto& s = pair_[p];
  const double n = s.n;
  const auto corr = [n](double sa, double saa, double sb, double sbb, double sab) {
    const double va = saa - sa * sa / n, vb = sbb - sb * sb / n;
    return va > 1e-9 && vb > 1e-9 ? (sab - sa * sb / n) / std::sqrt(va * vb) : 0.0;
  };
  const double l_own = corr(s.sl, s.sll, s.sL, s.sLL, s.slL), r_own = corr(s.sr, s.srr, s.sR, s.sRR, s.srR);
  const double l_other = corr(s.sl, s.sll, s.sR, s.sRR, s.slR), r_other = corr(s.sr, s.srr, s.sL, s.sLL, s.srL);
  s = pair_sums{};
  const double margin = (l_other + r_other) - (l_own + r_own);
  last_margin_[p] = margin;
  // A swap exchanges both channels: each must read more like the other foot than its own, and go
  // with the foot it is then given (a block in which everything moves together, or nothing does,
  // says nothing either way).
  bool vote = margin > swap_margin && l_other > l_own && r_other > r_own && l_other > 0 && r_other > 0;
  // One swapped pair puts a wrong channel among the other pairs' four too: only the pair that
  // fits the exchange best (of the last blocks) votes for it.
  for (std::size_t q = 0; q < swap_pairs; ++q) vote = vote && (q == p || margin >= last_margin_[q]);
  swap_recent_[p].add(vote);
  int votes = 0;
  for (const bool b : swap_recent_[p].counted()) votes += b;
  if (votes >= declare_of) swapped_[p] = true;
  if (votes <= clear_of) swapped_[p] = false;
  const bool a = compose(p), b = compose(p + sensors_per_foot);
  return a || b;
}

sensor_fault sensor_fault_detector::verdict(const cycle& c) const {
  const double n = static_cast<double>(c.samples);
  if (static_cast<double>(c.at_full_scale) >= 0.5 * n) return sensor_fault::saturated;
  if (c.max_n < dead_share * c.rest_peak_n) return sensor_fault::dead;
  if (c.max_n - c.min_n <= stuck_range_n) return sensor_fault::stuck;
  if (c.rough_samples == 0) return sensor_fault::none;
  const double m = static_cast<double>(c.rough_samples);
  double others[4];
  for (int j = 0; j < 4; ++j)
    others[j] = c.rest_rough_n[j] / m / std::max(c.rest_max_n[j] - c.rest_min_n[j], min_range_n);
  std::nth_element(others, others + 2, others + 4);
  const double median = 0.5 * (others[1] + others[2]);  // of four: the mean of the middle two
  const double own_n = c.rough_n / m;
  const double own = own_n / std::max(c.max_n - c.min_n, min_range_n);
  if (own_n > erratic_min_n && own > erratic_ratio * median) return sensor_fault::erratic;
  return sensor_fault::none;
}

bool sensor_fault_detector::record(std::size_t k, sensor_fault v) {
  recent_[k].add(v);
  int faulty = 0;
  std::array<int, static_cast<std::size_t>(last_sensor_fault) + 1> by_kind{};
  for (const auto f : recent_[k].counted()) {
    faulty += f != sensor_fault::none;
    ++by_kind[static_cast<std::size_t>(f)];
  }
  sensor_fault now = cycle_faults_[k];
  for (std::size_t f = 1; f < by_kind.size(); ++f)
    if (by_kind[f] >= declare_of) now = static_cast<sensor_fault>(f);
  if (faulty <= clear_of) now = sensor_fault::none;
  cycle_faults_[k] = now;
  return compose(k);
}

bool sensor_fault_detector::push(const force_array& force_n) {
  bool changed = false;
  for (std::size_t k = 0; k < sensor_count; ++k) {
    const std::size_t first = k / sensors_per_foot * sensors_per_foot;
    // The rest of the foot, each reading capped so that one pinned sensor cannot hold it up.
    double rest = 0;
    for (std::size_t j = first; j < first + sensors_per_foot; ++j)
      if (j != k) rest += std::min(force_n[j], 200.0);
    auto& c = cycle_[k];
    const double x = force_n[k];
    const double peak = std::max(peak_ema_n_[k], min_peak_n);
    const bool swing = rest < swing_share * peak;
    const bool stance = rest > stance_share * peak;
    if (swing && c.in_stance) {
      // A cycle has ended: judge it if its swing and stance were of a stride's length.
      const double sw = static_cast<double>(c.swing_n) / fs_hz_, st = static_cast<double>(c.stance_n) / fs_hz_;
      if (c.seen_swing && sw >= min_swing_s && sw <= max_swing_s && st >= min_stance_s && st <= max_stance_s) {
        peak_ema_n_[k] = 0.8 * peak_ema_n_[k] + 0.2 * c.rest_peak_n;
        changed = record(k, verdict(c)) || changed;
      }
      c = cycle{};
      c.after_stance = true;  // this swing follows a stance: the foot is stepping
    }
    if (swing) {
      if (!c.seen_swing || c.stance_n == 0) {
        c.seen_swing = true;
        ++c.swing_n;
      }
    } else if (stance && c.seen_swing) {
      c.in_stance = true;
    }
    if (c.in_stance) ++c.stance_n;
    if (c.seen_swing) {
      int j = 0;
      for (std::size_t o = first; o < first + sensors_per_foot; ++o) {
        if (o == k) continue;
        c.rest_max_n[j] = c.samples == 0 ? force_n[o] : std::max(c.rest_max_n[j], force_n[o]);
        c.rest_min_n[j] = c.samples == 0 ? force_n[o] : std::min(c.rest_min_n[j], force_n[o]);
        ++j;
      }
      if (c.samples == 0) {
        c.max_n = c.min_n = x;
      } else {
        c.max_n = std::max(c.max_n, x);
        c.min_n = std::min(c.min_n, x);
      }
      if (have_prev_ == 2) {  // the second difference: what the reading does beyond a straight line
        c.rough_n += std::abs(x - 2 * prev_[k] + prev2_[k]);
        j = 0;
        for (std::size_t o = first; o < first + sensors_per_foot; ++o)
          if (o != k) c.rest_rough_n[j++] += std::abs(force_n[o] - 2 * prev_[o] + prev2_[o]);
        ++c.rough_samples;
      }
      ++c.samples;
      c.at_full_scale += x >= 0.98 * full_scale_n_[k];
      if (c.in_stance) c.rest_peak_n = std::max(c.rest_peak_n, rest);
      if (c.samples > static_cast<std::size_t>((max_swing_s + max_stance_s) * fs_hz_)) c = cycle{};  // not a stride
    }
  }
  for (std::size_t p = 0; p < swap_pairs; ++p) {
    const std::size_t q = p + sensors_per_foot;
    if (!stepping(p) || !stepping(q)) continue;  // both feet in steady walking
    double left = 0, right = 0;
    for (std::size_t o = 0; o < sensors_per_foot; ++o) {
      if (o == p) continue;
      left += std::min(force_n[o], 200.0);
      right += std::min(force_n[o + sensors_per_foot], 200.0);
    }
    const double l = force_n[p], r = force_n[q];
    auto& s = pair_[p];
    s.n += 1;
    s.sl += l;
    s.sll += l * l;
    s.sr += r;
    s.srr += r * r;
    s.sL += left;
    s.sLL += left * left;
    s.sR += right;
    s.sRR += right * right;
    s.slL += l * left;
    s.slR += l * right;
    s.srL += r * left;
    s.srR += r * right;
    if (s.n >= swap_block_s * fs_hz_) changed = judge_pair(p) || changed;
  }
  prev2_ = prev_;
  prev_ = force_n;
  have_prev_ = std::min(have_prev_ + 1, 2);
  return changed;
}

}  // namespace insoled::core
