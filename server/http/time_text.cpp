#include "server/http/time_text.hpp"

#include <cmath>
#include <cstdio>

namespace insoled::server::http {

namespace {

// Reads exactly n digits at text[at..]; advances at.
std::optional<int> digits(std::string_view text, std::size_t& at, std::size_t n) {
  if (at + n > text.size()) return std::nullopt;
  int v = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const char c = text[at + i];
    if (c < '0' || c > '9') return std::nullopt;
    v = v * 10 + (c - '0');
  }
  at += n;
  return v;
}

}  // namespace

std::optional<double> parse_instant(std::string_view text, const core::time_zone& tz, bool end_of_day) {
  if (text.size() == 10) {
    const auto d = core::parse_civil_date(text);
    if (!d) return std::nullopt;
    return tz.day_start_t_s(end_of_day ? core::next_day(*d) : *d);
  }
  if (text.size() < 17 || (text[10] != 'T' && text[10] != 't')) return std::nullopt;
  const auto d = core::parse_civil_date(text.substr(0, 10));
  if (!d) return std::nullopt;
  std::size_t at = 11;
  const auto hh = digits(text, at, 2);
  if (!hh || at >= text.size() || text[at++] != ':') return std::nullopt;
  const auto mm = digits(text, at, 2);
  if (!mm) return std::nullopt;
  double sec = 0;
  if (at < text.size() && text[at] == ':') {
    ++at;
    const auto ss = digits(text, at, 2);
    if (!ss) return std::nullopt;
    sec = *ss;
    if (at < text.size() && text[at] == '.') {
      ++at;
      double scale = 0.1;
      const std::size_t first = at;
      while (at < text.size() && text[at] >= '0' && text[at] <= '9' && at - first < 9) {
        sec += scale * (text[at] - '0');
        scale /= 10;
        ++at;
      }
      if (at == first) return std::nullopt;
    }
  }
  if (*hh > 23 || *mm > 59 || sec >= 60) return std::nullopt;
  if (at >= text.size()) return std::nullopt;  // an offset is required
  int offset_s = 0;
  if (text[at] == 'Z' || text[at] == 'z') {
    ++at;
  } else if (text[at] == '+' || text[at] == '-') {
    const int sign = text[at++] == '-' ? -1 : 1;
    const auto oh = digits(text, at, 2);
    if (!oh || at >= text.size() || text[at++] != ':') return std::nullopt;
    const auto om = digits(text, at, 2);
    if (!om || *oh > 18 || *om > 59) return std::nullopt;
    offset_s = sign * (*oh * 3600 + *om * 60);
  } else {
    return std::nullopt;
  }
  if (at != text.size()) return std::nullopt;
  const double local_s = static_cast<double>(core::days_from_civil(*d)) * 86400.0 + *hh * 3600.0 + *mm * 60.0 + sec;
  return local_s - offset_s;
}

std::string iso_local(double t_s, const core::time_zone& tz) {
  const std::int32_t offset_s = tz.utc_offset_s(t_s);
  const double local_ms = std::round((t_s + offset_s) * 1000.0);
  const auto day = static_cast<long>(std::floor(local_ms / 86400000.0));
  auto ms_of_day = static_cast<long long>(local_ms - static_cast<double>(day) * 86400000.0);
  const auto date = core::civil_from_days(day);
  const int h = static_cast<int>(ms_of_day / 3600000), m = static_cast<int>(ms_of_day / 60000 % 60),
            s = static_cast<int>(ms_of_day / 1000 % 60), ms = static_cast<int>(ms_of_day % 1000);
  const int off = offset_s < 0 ? -offset_s : offset_s;
  char buf[48];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03d%c%02d:%02d", date.year % 10000, date.month,
                date.day, h, m, s, ms, offset_s < 0 ? '-' : '+', off / 3600 % 100, off / 60 % 60);
  return buf;
}

}  // namespace insoled::server::http
