#include "db/learnt_state_store.hpp"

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

}  // namespace

std::optional<core::wearer_learnt> load_learnt_state(connection& db, std::string_view identity) {
  statement st(db, "SELECT standing_block_means, swing_zero_n FROM learnt_state WHERE id = 1 AND identity = ?");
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
  return out;
}

void save_learnt_state(connection& db, std::string_view identity, const core::wearer_learnt& l, double t_s) {
  statement st(db,
               "INSERT OR REPLACE INTO learnt_state (id, identity, saved_t_s, standing_block_means, swing_zero_n) "
               "VALUES (1, ?, ?, COALESCE(?, x''), ?)");  // an empty BLOB binds as NULL
  st.bind(1, identity).bind(2, t_s);
  const auto& means = l.off_feet.block_means_n;
  st.bind(3, std::span<const std::byte>(to_blob(means.data(), means.size())));
  if (l.swing_zero_n)
    st.bind(4, std::span<const std::byte>(to_blob(l.swing_zero_n->data(), core::sensor_count)));
  else
    st.bind_null(4);
  st.run();
}

}  // namespace insoled::db
