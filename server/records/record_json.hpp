#pragma once
// A home's records read back from the JSON that server/records/activity_json.hpp writes (the
// uplink's items): episodes, gaps, daily summaries. Everything a peer sent is checked: types,
// finite numbers, ranges, lengths.
//
// Errors: record_error, one line naming the field ("episode.end_t_s: before start_t_s").

#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/daily/daily_summary.hpp"
#include "core/daily/episode.hpp"

namespace insoled::server::records {

class record_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

core::episode episode_from_json(const nlohmann::json& j);
core::gap gap_from_json(const nlohmann::json& j);
core::daily_summary summary_from_json(const nlohmann::json& j);

}  // namespace insoled::server::records
