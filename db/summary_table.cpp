#include "db/summary_table.hpp"

#include <bit>
#include <cstdint>

#include "db/connection.hpp"
#include "db/statement.hpp"

namespace insoled::db {

namespace {

constexpr const char* columns =
    "date, tz, coverage_s, valid, walking_s, standing_s, off_feet_s, walking_bouts, bouts_lt10s, "
    "bouts_10_30s, bouts_30_60s, bouts_ge60s, bout_median_s, bout_p90_s, bout_longest_s, steps, "
    "cadence_spm, sit_to_stand, walking_min_by_hour";

std::vector<std::byte> encode_hours(const std::array<double, 24>& h) {
  std::vector<std::byte> out(24 * 8);
  for (std::size_t i = 0; i < 24; ++i) {
    const auto bits = std::bit_cast<std::uint64_t>(h[i]);
    for (std::size_t b = 0; b < 8; ++b) out[i * 8 + b] = static_cast<std::byte>((bits >> (8 * b)) & 0xff);
  }
  return out;
}

std::array<double, 24> decode_hours(const std::vector<std::byte>& in) {
  std::array<double, 24> h{};
  for (std::size_t i = 0; i < 24 && (i + 1) * 8 <= in.size(); ++i) {
    std::uint64_t bits = 0;
    for (std::size_t b = 0; b < 8; ++b) bits |= static_cast<std::uint64_t>(in[i * 8 + b]) << (8 * b);
    h[i] = std::bit_cast<double>(bits);
  }
  return h;
}

}  // namespace

void put_summaries(connection& db, const std::vector<core::daily_summary>& days) {
  statement st(db, std::string("INSERT OR REPLACE INTO daily_summaries (") + columns +
                       ") VALUES (?1,?2,?3,?4,?5,?6,?7,?8,?9,?10,?11,?12,?13,?14,?15,?16,?17,?18,?19)");
  for (const auto& d : days) {
    const auto hours = encode_hours(d.walking_min_by_hour);
    st.bind(1, std::string_view(d.date))
        .bind(2, std::string_view(d.tz))
        .bind(3, d.coverage_s)
        .bind(4, d.valid ? 1 : 0)
        .bind(5, d.walking_s)
        .bind(6, d.standing_s)
        .bind(7, d.off_feet_s)
        .bind(8, std::int64_t{d.walking_bouts})
        .bind(9, std::int64_t{d.bouts_lt10s})
        .bind(10, std::int64_t{d.bouts_10_30s})
        .bind(11, std::int64_t{d.bouts_30_60s})
        .bind(12, std::int64_t{d.bouts_ge60s})
        .bind(13, d.bout_median_s)
        .bind(14, d.bout_p90_s)
        .bind(15, d.bout_longest_s)
        .bind(16, std::int64_t{d.steps})
        .bind(17, d.cadence_spm)
        .bind(18, std::int64_t{d.sit_to_stand})
        .bind(19, std::span<const std::byte>(hours));
    st.run();
  }
}

summary_query::summary_query(connection& db)
    : st_(db,
          std::string("SELECT ") + columns + " FROM daily_summaries WHERE date >= ?1 AND date <= ?2 ORDER BY date") {}

std::vector<core::daily_summary> summary_query::run(core::civil_date first, core::civil_date last) {
  auto& st = st_;
  reset_on_exit ready(st);
  const auto a = core::to_string(first), b = core::to_string(last);
  st.bind(1, std::string_view(a)).bind(2, std::string_view(b));
  std::vector<core::daily_summary> out;
  while (st.step()) {
    core::daily_summary d;
    d.date = st.column_text(0);
    d.tz = st.column_text(1);
    d.coverage_s = st.column_double(2);
    d.valid = st.column_int64(3) != 0;
    d.walking_s = st.column_double(4);
    d.standing_s = st.column_double(5);
    d.off_feet_s = st.column_double(6);
    d.walking_bouts = static_cast<long>(st.column_int64(7));
    d.bouts_lt10s = static_cast<long>(st.column_int64(8));
    d.bouts_10_30s = static_cast<long>(st.column_int64(9));
    d.bouts_30_60s = static_cast<long>(st.column_int64(10));
    d.bouts_ge60s = static_cast<long>(st.column_int64(11));
    d.bout_median_s = st.column_double(12);
    d.bout_p90_s = st.column_double(13);
    d.bout_longest_s = st.column_double(14);
    d.steps = static_cast<long>(st.column_int64(15));
    d.cadence_spm = st.column_double(16);
    d.sit_to_stand = static_cast<long>(st.column_int64(17));
    d.walking_min_by_hour = decode_hours(st.column_blob(18));
    out.push_back(std::move(d));
  }
  return out;
}

std::vector<core::daily_summary> get_summaries(connection& db, core::civil_date first, core::civil_date last) {
  return summary_query(db).run(first, last);
}

}  // namespace insoled::db
