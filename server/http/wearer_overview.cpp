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

list_position position_of(const wearer_row& r, const wearer_list_query& q) {
  list_position p;
  p.id = r.wearer.id;
  switch (q.sort) {
    case wearer_sort::name: p.name = r.wearer.name; break;
    case wearer_sort::id: break;
    case wearer_sort::walking_today: p.key = r.walking.today_walking_s.value_or(0); break;
    case wearer_sort::today_vs_baseline: p.key = today_vs_baseline(r.walking); break;
    case wearer_sort::week_vs_baseline: p.key = week_vs_baseline(r.walking); break;
    case wearer_sort::invalid_days: p.key = static_cast<double>(r.walking.invalid_days_7d); break;
    case wearer_sort::last_sample: p.key = r.live.last_sample_t_s; break;
  }
  return p;
}

bool comes_before(const list_position& a, const list_position& b, const wearer_list_query& q) {
  if (q.sort == wearer_sort::name && a.name != b.name) return q.descending ? a.name > b.name : a.name < b.name;
  if (q.sort != wearer_sort::name && q.sort != wearer_sort::id) {
    if (a.key.has_value() != b.key.has_value()) return a.key.has_value();  // missing last
    if (a.key && *a.key != *b.key) return q.descending ? *a.key > *b.key : *a.key < *b.key;
  }
  return q.descending && q.sort == wearer_sort::id ? a.id > b.id : a.id < b.id;
}

bool comes_before(const wearer_row& a, const wearer_row& b, const wearer_list_query& q) {
  return comes_before(position_of(a, q), position_of(b, q), q);
}

}  // namespace insoled::server::http
