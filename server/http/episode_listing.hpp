#pragma once
// One page of a wearer's episodes, newest first, as GET /episodes and `insoled episodes` list
// them: on the first page (no cursor) the episode in progress comes first, when it overlaps the
// range and has the state asked for; then the closed ones. The same over a home's SQLite reader
// and over any wearer_store (the hub's PostgreSQL).

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "db/store_reader.hpp"
#include "server/http/activity_export.hpp"

namespace insoled::server::http {

struct episode_page {
  std::vector<listed_episode> episodes;
  bool more = false;  // older episodes match too: ask again with before_start_t_s = the last start
};

// At most `limit` episodes of q (q.limit is ignored): `in_progress()` gives the open episode,
// `closed(q)` at most q.limit closed ones newest first. Throws what they throw.
episode_page list_episodes(const std::function<std::optional<core::episode>()>& in_progress,
                           const std::function<std::vector<core::episode>(const db::episode_page_query&)>& closed,
                           db::episode_page_query q, std::size_t limit);

// Over a home's reader.
episode_page list_episodes(db::store_reader& reader, db::episode_page_query q, std::size_t limit);

}  // namespace insoled::server::http
