#include "db/learnt_state_store.hpp"

#include <cmath>
#include <cstring>
#include <vector>

#include "db/connection.hpp"
#include "db/statement.hpp"

namespace insoled::db {

namespace {

// Doubles as BLOBs in the host's byte order (IEEE-754 binary64; the file stays on its host).
std::vector<std::byte> to_blob(const double* v, std::size_t n) {
  std::vector<std::byte> out(n * sizeof(double));
  if (n > 0) std::memcpy(out.data(), v, out.size());
  return out;
}

std::optional<std::vector<double>> from_blob(const std::vector<std::byte>& b) {
  if (b.size() % sizeof(double) != 0) return std::nullopt;
  std::vector<double> out(b.size() / sizeof(double));
  if (!b.empty()) std::memcpy(out.data(), b.data(), b.size());
  return out;
}

// The sensor faults as ten bytes (the sensor_fault codes) and ten declaration times (doubles).
constexpr std::size_t fault_blob_size = core::sensor_count * (1 + sizeof(double));

std::vector<std::byte> sensor_faults_blob(const core::sensor_fault_state& f) {
  std::vector<std::byte> out(fault_blob_size);
  for (std::size_t k = 0; k < core::sensor_count; ++k) out[k] = static_cast<std::byte>(f.fault[k]);
  std::memcpy(out.data() + core::sensor_count, f.since_t_s.data(), core::sensor_count * sizeof(double));
  return out;
}

std::optional<core::sensor_fault_state> sensor_faults_from_blob(const std::vector<std::byte>& b) {
  if (b.size() != fault_blob_size) return std::nullopt;
  core::sensor_fault_state out;
  std::memcpy(out.since_t_s.data(), b.data() + core::sensor_count, core::sensor_count * sizeof(double));
  for (std::size_t k = 0; k < core::sensor_count; ++k) {
    const auto code = static_cast<unsigned>(b[k]);
    if (code > static_cast<unsigned>(core::last_sensor_fault)) return std::nullopt;
    out.fault[k] = static_cast<core::sensor_fault>(code);
    if (!std::isfinite(out.since_t_s[k]) || out.since_t_s[k] < 0) return std::nullopt;
  }
  return out;
}

}  // namespace

std::optional<core::wearer_learnt> load_learnt_state(connection& db, std::string_view identity) {
  statement st(
      db, "SELECT standing_block_means, swing_zero_n, sensor_faults FROM learnt_state WHERE id = 1 AND identity = ?");
  st.bind(1, identity);
  if (!st.step()) return std::nullopt;
  core::wearer_learnt out;
  auto means = from_blob(st.column_blob(0));
  if (!means) return std::nullopt;
  out.off_feet.block_means_n = std::move(*means);
  if (!st.column_is_null(1)) {
    auto zeros = from_blob(st.column_blob(1));
    if (!zeros || zeros->size() != core::sensor_count) return std::nullopt;
    core::force_array z{};
    for (std::size_t k = 0; k < core::sensor_count; ++k) z[k] = (*zeros)[k];
    out.swing_zero_n = z;
  }
  if (!st.column_is_null(2)) {
    auto faults = sensor_faults_from_blob(st.column_blob(2));
    if (!faults) return std::nullopt;
    out.sensor_faults = *faults;
  }
  return out;
}

void save_learnt_state(connection& db, std::string_view identity, const core::wearer_learnt& l, double t_s) {
  statement st(db,
               "INSERT OR REPLACE INTO learnt_state (id, identity, saved_t_s, standing_block_means, swing_zero_n, "
               "sensor_faults) VALUES (1, ?, ?, COALESCE(?, x''), ?, ?)");  // an empty BLOB binds as NULL
  st.bind(1, identity).bind(2, t_s);
  const auto& means = l.off_feet.block_means_n;
  st.bind(3, std::span<const std::byte>(to_blob(means.data(), means.size())));
  if (l.swing_zero_n)
    st.bind(4, std::span<const std::byte>(to_blob(l.swing_zero_n->data(), core::sensor_count)));
  else
    st.bind_null(4);
  st.bind(5, std::span<const std::byte>(sensor_faults_blob(l.sensor_faults)));
  st.run();
}

}  // namespace insoled::db
