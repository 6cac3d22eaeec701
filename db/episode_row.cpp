#include "db/episode_row.hpp"

#include <cstdint>
#include <string_view>

#include "db/statement.hpp"

namespace insoled::db::detail {

void bind_episode(statement& st, const core::episode& e) {
  st.bind(1, static_cast<int>(e.st))
      .bind(2, e.start_t_s)
      .bind(3, e.end_t_s)
      .bind(4, std::int64_t{e.steps})
      .bind(5, std::string_view(e.classifier))
      .bind(6, e.mean_confidence)
      .bind(7, e.gap_s)
      .bind(8, std::int64_t{e.faulty_sensors});
}

core::episode read_episode(const statement& st) {
  core::episode e;
  e.st = static_cast<core::state>(st.column_int64(0));
  e.start_t_s = st.column_double(1);
  e.end_t_s = st.column_double(2);
  e.steps = static_cast<long>(st.column_int64(3));
  e.classifier = st.column_text(4);
  e.mean_confidence = st.column_double(5);
  e.gap_s = st.column_double(6);
  // Only the ten sensors' bits: a damaged value cannot name a sensor that does not exist.
  e.faulty_sensors = static_cast<std::uint16_t>(st.column_int64(7) & ((1 << core::sensor_count) - 1));
  return e;
}

}  // namespace insoled::db::detail
