#include "core/daily/wall_time.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace insoled::core {

namespace {

// Reads exactly `digits` decimal digits at text[pos].
std::optional<int> fixed_digits(std::string_view text, std::size_t pos, std::size_t digits) {
  if (pos + digits > text.size()) return std::nullopt;
  int v = 0;
  for (std::size_t i = pos; i < pos + digits; ++i) {
    if (text[i] < '0' || text[i] > '9') return std::nullopt;
    v = v * 10 + (text[i] - '0');
  }
  return v;
}

}  // namespace

std::optional<wall_time> parse_wall_time(std::string_view text) {
  if (text.size() < 10) return std::nullopt;
  const auto date = parse_civil_date(text.substr(0, 10));
  if (!date) return std::nullopt;
  wall_time w;
  w.date = *date;
  std::size_t pos = 10;
  if (pos < text.size() && (text[pos] == 'T' || text[pos] == ' ')) {
    const auto hh = fixed_digits(text, pos + 1, 2);
    const auto mm = fixed_digits(text, pos + 4, 2);
    if (!hh || !mm || text.size() < pos + 6 || text[pos + 3] != ':' || *hh > 23 || *mm > 59) return std::nullopt;
    double s = 0;
    pos += 6;
    if (pos < text.size() && text[pos] == ':') {
      const auto ss = fixed_digits(text, pos + 1, 2);
      if (!ss || *ss > 59) return std::nullopt;
      s = *ss;
      pos += 3;
      if (pos < text.size() && text[pos] == '.') {
        std::size_t end = pos + 1;
        while (end < text.size() && text[end] >= '0' && text[end] <= '9') ++end;
        if (end == pos + 1) return std::nullopt;
        double frac = 0;
        std::from_chars(text.data() + pos, text.data() + end, frac);
        s += frac;
        pos = end;
      }
    }
    w.seconds_of_day = *hh * 3600.0 + *mm * 60.0 + s;
  }
  if (pos < text.size()) {
    if (text[pos] == 'Z' && pos + 1 == text.size()) {
      w.utc_offset_s = 0;
    } else if ((text[pos] == '+' || text[pos] == '-') && text.size() == pos + 6 && text[pos + 3] == ':') {
      const auto oh = fixed_digits(text, pos + 1, 2);
      const auto om = fixed_digits(text, pos + 4, 2);
      if (!oh || !om || *oh > 23 || *om > 59) return std::nullopt;
      w.utc_offset_s = (text[pos] == '-' ? -1 : 1) * (*oh * 3600 + *om * 60);
    } else {
      return std::nullopt;
    }
  }
  return w;
}

double to_utc_s(const wall_time& w, const time_zone& tz) {
  const double local_s = static_cast<double>(days_from_civil(w.date)) * 86400.0 + w.seconds_of_day;
  if (w.utc_offset_s) return local_s - *w.utc_offset_s;
  // Offsets are within a day of UTC, so the offsets in force a day either side of local_s (read
  // as UTC) include every one that can map to it; t = local_s - o is a reading when o holds at t.
  std::optional<double> first;
  for (const double probe : {local_s - 86400.0, local_s, local_s + 86400.0}) {
    const double t = local_s - tz.utc_offset_s(probe);
    if (tz.utc_offset_s(t) == tz.utc_offset_s(probe) && (!first || t < *first)) first = t;
  }
  if (first) return *first;
  return local_s - tz.utc_offset_s(local_s - 86400.0);  // skipped: the old offset still holds
}

std::optional<double> parse_instant(std::string_view text) {
  const auto w = parse_wall_time(text);
  if (!w || !w->utc_offset_s) return std::nullopt;
  return to_utc_s(*w, time_zone::utc());
}

std::string format_wall_time(double t_s, const time_zone& tz, int decimals, bool z_for_utc) {
  const int offset_s = tz.utc_offset_s(t_s);
  const double scale = std::pow(10.0, decimals);
  // Rounded once, to the digits shown, so that 59.999 s never prints as "60".
  const double local = std::round((t_s + offset_s) * scale) / scale;
  const long days = static_cast<long>(std::floor(local / 86400.0));
  const double sod = local - static_cast<double>(days) * 86400.0;
  const int whole = static_cast<int>(std::floor(sod));
  char buf[48];
  std::snprintf(buf, sizeof buf, "T%02d:%02d:%02d", whole / 3600, whole / 60 % 60, whole % 60);
  std::string out = to_string(civil_from_days(days)) + buf;
  if (decimals > 0) {
    std::snprintf(buf, sizeof buf, "%.*f", decimals, sod - whole);
    out += buf + 1;  // ".25" from "0.25"
  }
  if (offset_s == 0 && z_for_utc) return out + "Z";
  const int a = std::abs(offset_s) / 60;
  std::snprintf(buf, sizeof buf, "%c%02d:%02d", offset_s < 0 ? '-' : '+', a / 60, a % 60);
  return out + buf;
}

}  // namespace insoled::core
