#pragma once
// One episode as a row of the episodes and in_progress tables (schema.hpp, version 1). Internal to
// db/: the store writes rows with it, the readers read them.

#include "core/daily/episode.hpp"

namespace insoled::db {
class statement;
}

namespace insoled::db::detail {

// The columns bind_episode binds (?1..?7) and read_episode reads (0..6), in order; cut_short is
// not among them (the in_progress table has none).
inline constexpr const char* episode_columns = "state, start_t_s, end_t_s, steps, classifier, mean_confidence, gap_s";

void bind_episode(statement& st, const core::episode& e);
// cut_short is left false.
core::episode read_episode(const statement& st);

}  // namespace insoled::db::detail
