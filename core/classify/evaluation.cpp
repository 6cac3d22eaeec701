#include "core/classify/evaluation.hpp"

#include <cassert>
#include <cmath>
#include <limits>
#include <optional>

#include "core/base/population_stats.hpp"

namespace insoled::core {

namespace {

constexpr double window_s = 1.0;

bool is_change(std::optional<state> a, std::optional<state> b, state from, state to) { return a == from && b == to; }

// Times of the predicted changes from -> to.
std::vector<double> predicted_changes(const recording& rec, std::span<const state> p, state from, state to) {
  std::vector<double> t;
  for (std::size_t i = 1; i < p.size(); ++i)
    if (p[i - 1] == from && p[i] == to) t.push_back(rec.samples[i].t_s);
  return t;
}

std::optional<double> nearest(const std::vector<double>& times, double t) {
  std::optional<double> best;
  for (double c : times)
    if (std::abs(c - t) <= window_s + 1e-9 && (!best || std::abs(c - t) < std::abs(*best - t))) best = c;
  return best;
}

delay_summary summarise(const std::vector<double>& d) {
  delay_summary s;
  s.count = d.size();
  if (d.empty()) return s;
  s.mean_ms = mean_of(d);
  s.sd_ms = population_sd(d);
  return s;
}

double share(std::size_t correct, std::size_t total) {
  return total ? static_cast<double>(correct) / static_cast<double>(total) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

void evaluation::add(const recording& rec, std::span<const state> predicted) {
  assert(predicted.size() == rec.samples.size());
  ++recordings_;
  samples_ += predicted.size();
  for (std::size_t i = 0; i < predicted.size(); ++i) {
    const std::optional<state> ref = rec.samples[i].reference;
    if (!ref) continue;
    const auto k = static_cast<std::size_t>(*ref);
    ++total_[k];
    if (predicted[i] == *ref) ++correct_[k];
  }
  const auto starts = predicted_changes(rec, predicted, state::standing, state::walking);
  const auto stops = predicted_changes(rec, predicted, state::walking, state::standing);
  for (std::size_t i = 1; i < rec.samples.size(); ++i) {
    const std::optional<state> a = rec.samples[i - 1].reference, b = rec.samples[i].reference;
    const double t = rec.samples[i].t_s;
    if (is_change(a, b, state::standing, state::walking)) {
      if (auto c = nearest(starts, t))
        start_ms_.push_back((*c - t) * 1000.0);
      else
        ++missed_start_;
    } else if (is_change(a, b, state::walking, state::standing)) {
      if (auto c = nearest(stops, t))
        stop_ms_.push_back((*c - t) * 1000.0);
      else
        ++missed_stop_;
    }
  }
}

evaluation_summary evaluation::summary() const {
  evaluation_summary s;
  s.standing = share(correct_[0], total_[0]);
  s.walking = share(correct_[1], total_[1]);
  s.off_feet = share(correct_[2], total_[2]);
  if (total_[0] && total_[1])
    s.mean = 0.5 * (s.standing + s.walking);
  else
    s.mean = total_[0] ? s.standing : s.walking;
  s.standing_samples = total_[0];
  s.walking_samples = total_[1];
  s.off_feet_samples = total_[2];
  s.delay_start_ms = summarise(start_ms_);
  s.delay_stop_ms = summarise(stop_ms_);
  s.missed_start = missed_start_;
  s.missed_stop = missed_stop_;
  s.samples = samples_;
  s.recordings = recordings_;
  return s;
}

}  // namespace insoled::core
