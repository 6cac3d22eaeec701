#include "core/daily/tzif_parser.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <utility>

namespace insoled::core {

namespace {

// RFC 8536 section 3.2: a UT offset SHOULD be within -89999..93599 s; we refuse anything else.
constexpr std::int32_t min_utoff_s = -89999, max_utoff_s = 93599;

class reader {
 public:
  explicit reader(std::span<const std::byte> b) : b_(b) {}
  bool has(std::size_t n) const { return pos_ + n <= b_.size(); }
  std::uint64_t be(std::size_t n) {  // big-endian unsigned, n bytes; REQUIRES has(n)
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < n; ++i) v = (v << 8) | static_cast<std::uint8_t>(b_[pos_ + i]);
    pos_ += n;
    return v;
  }
  void skip(std::size_t n) { pos_ += n; }
  std::size_t pos() const { return pos_; }
  std::span<const std::byte> rest() const { return b_.subspan(pos_); }

 private:
  std::span<const std::byte> b_;
  std::size_t pos_ = 0;
};

struct header {
  int version = 0;
  std::uint32_t isutcnt, isstdcnt, leapcnt, timecnt, typecnt, charcnt;
};

std::optional<header> read_header(reader& r) {
  if (!r.has(44)) return std::nullopt;
  if (r.be(4) != 0x545a6966) return std::nullopt;  // "TZif"
  header h;
  const auto v = r.be(1);
  h.version = v == 0 ? 1 : static_cast<int>(v - '0');
  r.skip(15);
  h.isutcnt = static_cast<std::uint32_t>(r.be(4));
  h.isstdcnt = static_cast<std::uint32_t>(r.be(4));
  h.leapcnt = static_cast<std::uint32_t>(r.be(4));
  h.timecnt = static_cast<std::uint32_t>(r.be(4));
  h.typecnt = static_cast<std::uint32_t>(r.be(4));
  h.charcnt = static_cast<std::uint32_t>(r.be(4));
  // RFC 8536: at least one local time type, and at most 256 (they are indexed by one octet).
  if (h.typecnt == 0 || h.typecnt > 256) return std::nullopt;
  return h;
}

// In 64-bit arithmetic: the counts are 32-bit and a forged header would wrap a 32-bit sum (then
// has() passed for a block of gigabytes; found by fuzzing).
std::size_t block_size(const header& h, std::size_t time_size) {
  const auto n = [](std::uint32_t c) { return static_cast<std::size_t>(c); };
  return n(h.timecnt) * time_size + n(h.timecnt) + n(h.typecnt) * 6 + n(h.charcnt) + n(h.leapcnt) * (time_size + 4) +
         n(h.isstdcnt) + n(h.isutcnt);
}

// --- POSIX TZ rules (POSIX.1 section 8.3, with RFC 8536's extensions of hours to +-167) ---

struct rule_date {
  char kind = 'M';  // 'M' month.week.day, 'J' Julian 1..365 without Feb 29, 'D' zero-based day
  int a = 0, b = 0, c = 0;
  std::int32_t time_s = 7200;
};

class tz_lexer {
 public:
  explicit tz_lexer(std::string_view s) : s_(s) {}
  bool done() const { return i_ >= s_.size(); }
  bool at(char c) const { return i_ < s_.size() && s_[i_] == c; }
  bool eat(char c) {
    if (i_ < s_.size() && s_[i_] == c) return ++i_, true;
    return false;
  }
  bool name() {
    if (eat('<')) {
      while (i_ < s_.size() && s_[i_] != '>') ++i_;
      return eat('>');
    }
    const auto start = i_;
    while (i_ < s_.size() && std::isalpha(static_cast<unsigned char>(s_[i_]))) ++i_;
    return i_ - start >= 3;
  }
  // 1 to 3 digits: every number of a TZ rule (hours to 167, days to 365) fits, nothing overflows.
  bool number(int& v) {
    const auto start = i_;
    v = 0;
    while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) {
      if (i_ - start == 3) return false;
      v = v * 10 + (s_[i_++] - '0');
    }
    return i_ > start;
  }
  // [+-]hh[:mm[:ss]] in seconds
  bool clock(std::int32_t& out) {
    int sign = 1;
    if (eat('-'))
      sign = -1;
    else
      eat('+');
    int h = 0, m = 0, sec = 0;
    if (!number(h)) return false;
    if (eat(':') && !number(m)) return false;
    if (eat(':') && !number(sec)) return false;
    if (h > 167 || m > 59 || sec > 59) return false;  // POSIX.1-2017's range for rule times
    out = sign * (h * 3600 + m * 60 + sec);
    return true;
  }
  bool date(rule_date& d) {
    if (eat('M')) {
      d.kind = 'M';
      if (!number(d.a) || !eat('.') || !number(d.b) || !eat('.') || !number(d.c)) return false;
      if (d.a < 1 || d.a > 12 || d.b < 1 || d.b > 5 || d.c > 6) return false;
    } else if (eat('J')) {
      d.kind = 'J';
      if (!number(d.a) || d.a < 1 || d.a > 365) return false;
    } else {
      d.kind = 'D';
      if (!number(d.a) || d.a > 365) return false;
    }
    if (eat('/')) return clock(d.time_s);
    return true;
  }

 private:
  std::string_view s_;
  std::size_t i_ = 0;
};

bool is_leap(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

// Local seconds since 1970 (without the rule's time) of the rule's day in year y.
long rule_day(const rule_date& d, int y) {
  const long jan1 = days_from_civil({y, 1, 1});
  if (d.kind == 'J') return jan1 + d.a - 1 + ((is_leap(y) && d.a >= 60) ? 1 : 0);
  if (d.kind == 'D') return jan1 + d.a;
  const long first = days_from_civil({y, d.a, 1});
  const long weekday_first = ((first % 7) + 7 + 4) % 7;  // 1970-01-01 was a Thursday (4)
  long day = first + ((d.c - weekday_first) + 7) % 7 + 7L * (d.b - 1);
  const int next_month_y = d.a == 12 ? y + 1 : y;
  const long next_first = days_from_civil({next_month_y, d.a == 12 ? 1 : d.a + 1, 1});
  while (day >= next_first) day -= 7;  // week 5: the last such weekday
  return day;
}

}  // namespace

std::optional<posix_tz_table> expand_posix_tz(std::string_view rule, int first_year, int last_year) {
  tz_lexer lx(rule);
  std::int32_t std_posix = 0;
  if (!lx.name() || !lx.clock(std_posix)) return std::nullopt;
  posix_tz_table out;
  out.std_offset_s = -std_posix;  // POSIX offsets are west-positive
  if (out.std_offset_s < min_utoff_s || out.std_offset_s > max_utoff_s) return std::nullopt;
  if (lx.done()) return out;
  if (!lx.name()) return std::nullopt;
  std::int32_t dst_offset = out.std_offset_s + 3600;
  if (!lx.done() && !lx.at(',')) {
    std::int32_t dst_posix = 0;
    if (!lx.clock(dst_posix)) return std::nullopt;
    dst_offset = -dst_posix;
  }
  if (dst_offset < min_utoff_s || dst_offset > max_utoff_s) return std::nullopt;
  rule_date start, end;
  if (!lx.eat(',') || !lx.date(start) || !lx.eat(',') || !lx.date(end) || !lx.done()) return std::nullopt;
  for (int y = first_year; y <= last_year; ++y) {
    // The start is given in standard time, the end in daylight time.
    const std::int64_t on = rule_day(start, y) * 86400L + start.time_s - out.std_offset_s;
    const std::int64_t off = rule_day(end, y) * 86400L + end.time_s - dst_offset;
    out.transitions.push_back({on, dst_offset});
    out.transitions.push_back({off, out.std_offset_s});
  }
  std::sort(out.transitions.begin(), out.transitions.end(),
            [](const auto& a, const auto& b) { return a.utc_t_s < b.utc_t_s; });
  // A rule whose change and change back fall on one instant has no order: malformed.
  for (std::size_t i = 1; i < out.transitions.size(); ++i)
    if (out.transitions[i].utc_t_s == out.transitions[i - 1].utc_t_s) return std::nullopt;
  return out;
}

std::optional<time_zone> parse_tzif(std::string name, std::span<const std::byte> bytes, int last_year) {
  reader r(bytes);
  const auto h1 = read_header(r);
  if (!h1 || h1->version < 2 || !r.has(block_size(*h1, 4))) return std::nullopt;
  r.skip(block_size(*h1, 4));
  const auto h = read_header(r);
  if (!h || !r.has(block_size(*h, 8))) return std::nullopt;

  // RFC 8536: transition times strictly ascending, UT offsets within -89999..93599 s (-25 h to
  // +26 h). Anything else is refused: time_zone requires a sorted table, and the day arithmetic
  // of the summaries assumes a local day is about a day long.
  std::vector<std::int64_t> times(h->timecnt);
  for (auto& t : times) t = static_cast<std::int64_t>(r.be(8));
  for (std::size_t i = 1; i < times.size(); ++i)
    if (times[i] <= times[i - 1]) return std::nullopt;
  std::vector<std::uint8_t> idx(h->timecnt);
  for (auto& i : idx) {
    i = static_cast<std::uint8_t>(r.be(1));
    if (i >= h->typecnt) return std::nullopt;
  }
  std::vector<std::int32_t> offsets(h->typecnt);
  for (auto& o : offsets) {
    o = static_cast<std::int32_t>(static_cast<std::uint32_t>(r.be(4)));
    if (o < min_utoff_s || o > max_utoff_s) return std::nullopt;
    r.skip(2);  // isdst, desigidx
  }
  r.skip(h->charcnt + h->leapcnt * 12 + h->isstdcnt + h->isutcnt);

  std::vector<zone_transition> table;
  for (std::size_t i = 0; i < times.size(); ++i) table.push_back({times[i], offsets[idx[i]]});

  // Footer: "\n" rule "\n".
  const auto rest = r.rest();
  std::string footer;
  if (!rest.empty() && static_cast<char>(rest[0]) == '\n') {
    for (std::size_t i = 1; i < rest.size() && static_cast<char>(rest[i]) != '\n'; ++i)
      footer.push_back(static_cast<char>(rest[i]));
  }
  if (!footer.empty()) {
    const std::int64_t last = table.empty() ? INT64_MIN : table.back().utc_t_s;
    // The rule extends the table from the year of its last transition. That day is clamped to
    // 1900..last_year first: a table ending before 1900 starts the rule in 1900, and a forged time
    // billions of years away never reaches the calendar (whose year is an int).
    const std::int64_t from_day = days_from_civil({1900, 1, 1});
    const std::int64_t to_day = std::max<std::int64_t>(from_day, days_from_civil({last_year, 12, 31}));
    const long last_day = static_cast<long>(std::clamp(last / 86400, from_day, to_day));
    const int first_year = table.empty() ? 1970 : civil_from_days(last_day).year;
    const auto ext = expand_posix_tz(footer, first_year, last_year);
    if (!ext) return std::nullopt;
    for (const auto& t : ext->transitions)
      if (t.utc_t_s > last) table.push_back(t);
    if (table.empty()) return time_zone(std::move(name), ext->std_offset_s, {});
  }
  return time_zone(std::move(name), offsets[0], std::move(table));
}

}  // namespace insoled::core
