#pragma once
// The live stream's JSON messages (docs/api.md, "Live stream"), each built once for every client.

#include <deque>
#include <memory>
#include <string>
#include <utility>

#include "core/daily/time_zone.hpp"
#include "server/http/sample_decimator.hpp"
#include "server/link/status_board.hpp"

namespace insoled::server::http {

using shared_text = std::shared_ptr<const std::string>;

// {"type":"sample", "t_s", "force_n":[10], "grf_n", "grf_l_n", "grf_r_n", "cop_m":{"x","y"},
//  "cop_l_m", "cop_r_m", "state", "probability", "walking_probability", "samples"}
shared_text sample_message(const stream_sample& s);
// {"type":"episode", "event":"started"|"ended", "episode":{... as GET /episodes}}
shared_text episode_message(const episode_event& e, const std::string& wearer_id, const core::time_zone& tz);
// {"type":"status", "t_s", "link", "counters", "samples", "state", "lag_s"}
shared_text status_message(const status_snapshot& s, double now_s, double lag_s);
// {"type":"history", "samples":[sample messages, oldest first], "episodes":[episode messages,
//  oldest first]}: what a new client gets first, in one message (the texts are joined, not
// parsed again). `samples` holds (t_s, sample message) as the hub keeps them.
shared_text history_message(const std::deque<std::pair<double, shared_text>>& samples,
                            const std::deque<shared_text>& episodes);

}  // namespace insoled::server::http
