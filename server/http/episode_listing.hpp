#pragma once
// One page of a wearer's episodes, newest first, as GET /episodes and `insoled episodes` list
// them: on the first page (no cursor) the episode in progress comes first, when it overlaps the
// range and has the state asked for; then the closed ones.

#include <cstddef>
#include <vector>

#include "db/store_reader.hpp"
#include "server/http/activity_export.hpp"

namespace insoled::server::http {

struct episode_page {
  std::vector<listed_episode> episodes;
  bool more = false;  // older episodes match too: ask again with before_start_t_s = the last start
};

// At most `limit` episodes of q (q.limit is ignored). Throws what the reader throws.
episode_page list_episodes(db::store_reader& reader, db::episode_page_query q, std::size_t limit);

}  // namespace insoled::server::http
