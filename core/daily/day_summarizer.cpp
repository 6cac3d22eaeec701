#include "core/daily/day_summarizer.hpp"

#include <algorithm>
#include <cmath>

#include "core/base/written_resolution.hpp"

namespace insoled::core {

namespace {

constexpr double adjacent_s = 1e-6;  // episodes this close are back to back

// Adds sign * the minutes of [a, b) to the local wall-clock hours they fall in.
void add_by_hour(const time_zone& tz, double a, double b, double sign, std::array<double, 24>& hours) {
  while (a < b) {
    const double local = tz.local_s(a);
    const double in_hour = local - 3600.0 * std::floor(local / 3600.0);
    double next = a + (3600.0 - in_hour);
    if (const auto tr = tz.next_transition_after(a); tr && *tr < next) next = *tr;
    next = std::min(next, b);
    const auto hour =
        static_cast<std::size_t>(std::floor((local - 86400.0 * std::floor(local / 86400.0)) / 3600.0)) % 24;
    hours[hour] += sign * (next - a) / 60.0;
    a = next;
  }
}

double overlap(double a0, double a1, double b0, double b1) {
  return std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
}

// Percentile p (0..1) of sorted values, linear interpolation between closest ranks.
double percentile(const std::vector<double>& v, double p) {
  if (v.empty()) return 0;
  const double pos = p * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace

daily_summary summarize_day(const time_zone& tz, civil_date day, std::span<const episode> eps,
                            std::span<const gap> gaps, const summary_rules& rules) {
  daily_summary s;
  s.date = to_string(day);
  s.tz = tz.name();
  const double ds = tz.day_start_t_s(day);
  const double de = tz.day_start_t_s(next_day(day));
  std::vector<double> bouts;
  double walking_steps = 0;

  auto it = std::lower_bound(eps.begin(), eps.end(), ds - adjacent_s,
                             [](const episode& e, double t) { return e.end_t_s < t; });
  for (; it != eps.end() && it->start_t_s < de; ++it) {
    const episode& e = *it;
    if (it != eps.begin()) {
      const episode& prev = *std::prev(it);
      if (prev.st == state::off_feet && e.st != state::off_feet && e.start_t_s >= ds &&
          std::abs(e.start_t_s - prev.end_t_s) < adjacent_s)
        ++s.sit_to_stand;
    }
    const double a = std::max(e.start_t_s, ds), b = std::min(e.end_t_s, de);
    if (!(b > a)) continue;
    double covered = b - a;
    std::array<double, 24> hours{};
    const bool walking = e.st == state::walking;
    if (walking) add_by_hour(tz, a, b, 1.0, hours);
    auto g =
        std::lower_bound(gaps.begin(), gaps.end(), e.start_t_s, [](const gap& x, double t) { return x.start_t_s < t; });
    for (; g != gaps.end() && g->start_t_s < e.end_t_s; ++g) {
      if (g->end_t_s > e.end_t_s + adjacent_s) continue;  // not one of its holes
      const double ga = std::max(g->start_t_s, a), gb = std::min(g->end_t_s, b);
      if (!(gb > ga)) continue;
      covered -= overlap(ga, gb, a, b);
      if (walking) add_by_hour(tz, ga, gb, -1.0, hours);
    }
    covered = std::max(0.0, covered);
    s.coverage_s += covered;
    switch (e.st) {
      case state::walking: s.walking_s += covered; break;
      case state::standing: s.standing_s += covered; break;
      case state::off_feet: s.off_feet_s += covered; break;
    }
    if (walking) {
      for (std::size_t h = 0; h < 24; ++h) s.walking_min_by_hour[h] += std::max(0.0, hours[h]);
      if (e.covered_s() > 0) walking_steps += static_cast<double>(e.steps) * covered / e.covered_s();
      if (e.start_t_s >= ds) bouts.push_back(e.duration_s());
    }
  }

  std::sort(bouts.begin(), bouts.end());
  s.walking_bouts = static_cast<long>(bouts.size());
  for (const double d : bouts) {
    if (d < 10)
      ++s.bouts_lt10s;
    else if (d < 30)
      ++s.bouts_10_30s;
    else if (d < 60)
      ++s.bouts_30_60s;
    else
      ++s.bouts_ge60s;
  }
  s.bout_median_s = round_to_ms(percentile(bouts, 0.5));
  s.bout_p90_s = round_to_ms(percentile(bouts, 0.9));
  s.bout_longest_s = bouts.empty() ? 0 : bouts.back();
  s.steps = std::lround(walking_steps);
  s.cadence_spm = s.walking_s > 0 ? round_to_decimals(60.0 * walking_steps / s.walking_s, cadence_decimals) : 0;
  // Written at the resolution of core/base/written_resolution.hpp; coverage is the sum of the
  // three rounded parts, so that the contract coverage = walking + standing + off feet holds to
  // the millisecond in every copy of the summary.
  s.walking_s = round_to_ms(s.walking_s);
  s.standing_s = round_to_ms(s.standing_s);
  s.off_feet_s = round_to_ms(s.off_feet_s);
  s.coverage_s = round_to_ms(s.walking_s + s.standing_s + s.off_feet_s);
  for (double& m : s.walking_min_by_hour) m = round_to_decimals(m, minutes_decimals);
  s.valid = s.coverage_s >= rules.valid_min_coverage_h * 3600.0;
  return s;
}

std::vector<daily_summary> summarize_days(const time_zone& tz, civil_date first, civil_date last,
                                          std::span<const episode> episodes, std::span<const gap> gaps,
                                          const summary_rules& rules) {
  std::vector<daily_summary> out;
  for (civil_date d = first; d <= last; d = next_day(d)) out.push_back(summarize_day(tz, d, episodes, gaps, rules));
  return out;
}

}  // namespace insoled::core
