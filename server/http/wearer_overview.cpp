#include <tuple>

#include "server/http/wearer_store.hpp"

namespace insoled::server::http {

walking_overview overview_of(const std::vector<core::daily_summary>& days, core::civil_date today) {
  walking_overview o;
  o.today = core::to_string(today);
  const long t = core::days_from_civil(today);
  double week_sum = 0, base_sum = 0;
  int week_n = 0, base_n = 0;
  std::array<bool, 7> seen_before{};  // today-7 .. today-1 with a valid summary
  for (const auto& d : days) {
    const auto date = core::parse_civil_date(d.date);
    if (!date) continue;
    const long age = t - core::days_from_civil(*date);  // 0 today
    if (age < 0 || age > 13) continue;
    if (age == 0) o.today_walking_s = d.walking_s;
    if (age <= 6) {
      o.last_7d_walking_s[static_cast<std::size_t>(6 - age)] = d.walking_s;
      o.last_7d_valid[static_cast<std::size_t>(6 - age)] = d.valid;
      if (d.valid) week_sum += d.walking_s, ++week_n;
    } else if (d.valid) {
      base_sum += d.walking_s, ++base_n;
    }
    if (age >= 1 && age <= 7 && d.valid) seen_before[static_cast<std::size_t>(age - 1)] = true;
  }
  if (week_n) o.week_walking_s = week_sum / week_n;
  if (base_n) o.baseline_walking_s = base_sum / base_n;
  for (bool v : seen_before) o.invalid_days_7d += v ? 0 : 1;
  return o;
}

namespace {
std::optional<double> ratio(std::optional<double> a, std::optional<double> b) {
  if (!a || !b || *b <= 0) return std::nullopt;
  return *a / *b;
}
}  // namespace

std::optional<double> today_vs_baseline(const walking_overview& o) {
  return ratio(o.today_walking_s.value_or(0), o.baseline_walking_s);
}
std::optional<double> week_vs_baseline(const walking_overview& o) {
  return ratio(o.week_walking_s, o.baseline_walking_s);
}

bool comes_before(const wearer_row& a, const wearer_row& b, const wearer_list_query& q) {
  auto key = [&](const wearer_row& r) -> std::optional<double> {
    switch (q.sort) {
      case wearer_sort::walking_today: return r.walking.today_walking_s.value_or(0);
      case wearer_sort::today_vs_baseline: return today_vs_baseline(r.walking);
      case wearer_sort::week_vs_baseline: return week_vs_baseline(r.walking);
      case wearer_sort::invalid_days: return static_cast<double>(r.walking.invalid_days_7d);
      case wearer_sort::last_sample: return r.live.last_sample_t_s;
      default: return std::nullopt;
    }
  };
  if (q.sort == wearer_sort::name && a.wearer.name != b.wearer.name)
    return q.descending ? a.wearer.name > b.wearer.name : a.wearer.name < b.wearer.name;
  if (q.sort != wearer_sort::name && q.sort != wearer_sort::id) {
    const auto ka = key(a), kb = key(b);
    if (ka.has_value() != kb.has_value()) return ka.has_value();  // missing last
    if (ka && *ka != *kb) return q.descending ? *ka > *kb : *ka < *kb;
  }
  return q.descending && q.sort == wearer_sort::id ? a.wearer.id > b.wearer.id : a.wearer.id < b.wearer.id;
}

}  // namespace insoled::server::http
