#pragma once
// One episode as a row of the episodes and in_progress tables (schema.hpp, version 1; faulty_sensors since 8). Internal
// to db/: the store writes rows with it, the readers read them.

#include "core/daily/episode.hpp"

namespace insoled::db {
class statement;
}

namespace insoled::db::detail {

// The columns bind_episode binds (?1..?8) and read_episode reads (0..7), in order; cut_short is
// not among them (the in_progress table has none). faulty_sensors is schema version 8.
inline constexpr int episode_column_count = 8;
inline constexpr const char* episode_columns =
    "state, start_t_s, end_t_s, steps, classifier, mean_confidence, gap_s, faulty_sensors";

void bind_episode(statement& st, const core::episode& e);
// cut_short is left false.
core::episode read_episode(const statement& st);

}  // namespace insoled::db::detail
