#include "core/daily/time_zone.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>

namespace insoled::core {

namespace {
constexpr double day_s = 86400;
}

time_zone::time_zone(std::string name, std::int32_t initial_offset_s, std::vector<zone_transition> transitions)
    : name_(std::move(name)), initial_offset_s_(initial_offset_s), transitions_(std::move(transitions)) {
  assert(std::is_sorted(transitions_.begin(), transitions_.end(),
                        [](const auto& a, const auto& b) { return a.utc_t_s < b.utc_t_s; }));
}

std::int32_t time_zone::utc_offset_s(double t_s) const {
  const auto it =
      std::upper_bound(transitions_.begin(), transitions_.end(), t_s,
                       [](double t, const zone_transition& z) { return t < static_cast<double>(z.utc_t_s); });
  return it == transitions_.begin() ? initial_offset_s_ : std::prev(it)->offset_s;
}

civil_date time_zone::local_date(double t_s) const {
  return civil_from_days(static_cast<long>(std::floor(local_s(t_s) / day_s)));
}

std::optional<double> time_zone::next_transition_after(double t_s) const {
  const auto it =
      std::upper_bound(transitions_.begin(), transitions_.end(), t_s,
                       [](double t, const zone_transition& z) { return t < static_cast<double>(z.utc_t_s); });
  if (it == transitions_.end()) return std::nullopt;
  return static_cast<double>(it->utc_t_s);
}

double time_zone::day_start_t_s(civil_date d) const {
  const double local_midnight = static_cast<double>(days_from_civil(d)) * day_s;
  // Every offset in force within two days of the midnight is a candidate; the earliest instant
  // whose local time is that midnight wins (a repeated midnight counts from its first time).
  std::vector<std::int32_t> offsets{utc_offset_s(local_midnight - 2 * day_s)};
  for (auto t = next_transition_after(local_midnight - 2 * day_s); t && *t < local_midnight + 2 * day_s;
       t = next_transition_after(*t))
    offsets.push_back(utc_offset_s(*t));
  std::optional<double> best;
  for (const auto o : offsets) {
    const double t = local_midnight - o;
    if (utc_offset_s(t) == o && (!best || t < *best)) best = t;
  }
  if (best) return *best;
  // Midnight skipped: the day starts at the change that jumps over it.
  for (auto t = next_transition_after(local_midnight - 2 * day_s); t; t = next_transition_after(*t))
    if (local_s(*t) >= local_midnight) return *t;
  return local_midnight - utc_offset_s(local_midnight);  // not reached for a consistent table
}

}  // namespace insoled::core
