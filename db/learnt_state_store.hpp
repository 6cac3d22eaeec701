#pragma once
// The learnt_state table (schema.hpp, version 7; sensor_faults since 8): what the daemon's
// pipeline has learnt about the wearer and their insole (core::wearer_learnt: the off-feet rule's
// standing load, the swing zeros, the sensor faults and since when), kept so that a
// restart or a crash does not learn it again from scratch. One row, tagged with the identity of
// the configuration it was learnt under (the wearer and the insole); a row of another identity
// is never restored.

#include <optional>
#include <string>
#include <string_view>

#include "core/classify/sample_pipeline.hpp"

namespace insoled::db {

class connection;

// What is stored under `identity`, or nullopt when the file holds nothing or another identity's.
// A row that cannot be read as a state (damaged BLOBs) is nullopt too. REQUIRES: schema >= 8.
// Throws sqlite_error.
std::optional<core::wearer_learnt> load_learnt_state(connection& db, std::string_view identity);

// Replaces the row with `l` under `identity`, saved at host time `t_s`. Throws sqlite_error.
void save_learnt_state(connection& db, std::string_view identity, const core::wearer_learnt& l, double t_s);

}  // namespace insoled::db
