#include "server/http/episode_listing.hpp"

namespace insoled::server::http {

episode_page list_episodes(db::store_reader& reader, db::episode_page_query q, std::size_t limit) {
  episode_page page;
  if (!q.before_start_t_s) {
    const auto open = reader.in_progress();
    if (open && open->start_t_s < q.to_t_s && open->end_t_s > q.from_t_s && (!q.state || *q.state == open->st))
      page.episodes.push_back({*open, true});
  }
  if (page.episodes.size() >= limit) {
    page.more = true;
    return page;
  }
  q.limit = limit - page.episodes.size() + 1;  // one more tells whether there are more
  auto closed = reader.episodes(q);
  page.more = closed.size() == q.limit;
  if (page.more) closed.pop_back();
  for (auto& e : closed) page.episodes.push_back({std::move(e), false});
  return page;
}

}  // namespace insoled::server::http
