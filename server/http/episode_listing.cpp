#include "server/http/episode_listing.hpp"

namespace insoled::server::http {

episode_page list_episodes(const std::function<std::optional<core::episode>()>& in_progress,
                           const std::function<std::vector<core::episode>(const db::episode_page_query&)>& closed,
                           db::episode_page_query q, std::size_t limit) {
  episode_page page;
  if (!q.before_start_t_s) {
    const auto open = in_progress();
    if (open && open->start_t_s < q.to_t_s && open->end_t_s > q.from_t_s && (!q.state || *q.state == open->st))
      page.episodes.push_back({*open, true});
  }
  if (page.episodes.size() >= limit) {
    page.more = true;
    return page;
  }
  q.limit = limit - page.episodes.size() + 1;  // one more tells whether there are more
  auto rows = closed(q);
  page.more = rows.size() == q.limit;
  if (page.more) rows.pop_back();
  for (auto& e : rows) page.episodes.push_back({std::move(e), false});
  return page;
}

episode_page list_episodes(db::store_reader& reader, db::episode_page_query q, std::size_t limit) {
  return list_episodes([&] { return reader.in_progress(); },
                       [&](const db::episode_page_query& p) { return reader.episodes(p); }, q, limit);
}

}  // namespace insoled::server::http
