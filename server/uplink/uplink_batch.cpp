#include "server/uplink/uplink_batch.hpp"

#include <map>
#include <stdexcept>

#include "server/records/activity_json.hpp"

namespace insoled::server::uplink {

using nlohmann::json;

built_batch build_batch(const std::vector<db::outbox_entry>& entries, const std::optional<core::episode>& in_progress,
                        const json* status, double sent_t_s, std::size_t max_bytes) {
  built_batch b;
  json body = {{"sent_t_s", sent_t_s}};
  body["in_progress"] = in_progress ? records::episode_json(*in_progress) : json(nullptr);
  if (status) body["status"] = *status;
  std::size_t bytes = body.dump().size() + 16;
  json items = json::array();
  for (const auto& e : entries) {
    json item;
    if (const auto* ep = std::get_if<core::episode>(&e.item))
      item = {{"id", e.id}, {"episode", records::episode_json(*ep)}};
    else if (const auto* g = std::get_if<core::gap>(&e.item))
      item = {{"id", e.id}, {"gap", records::gap_json(*g)}};
    else if (const auto* d = std::get_if<core::daily_summary>(&e.item))
      item = {{"id", e.id}, {"summary", records::day_json(*d)}};
    else {
      b.vanished.emplace_back(e.id, e.version);
      continue;
    }
    const auto n = item.dump().size() + 1;
    if (!b.sent.empty() && bytes + n > max_bytes) {
      b.full = true;
      break;
    }
    bytes += n;
    items.push_back(std::move(item));
    b.sent.emplace_back(e.id, e.version);
  }
  body["items"] = std::move(items);
  b.body = body.dump();
  return b;
}

batch_answer read_answer(const std::string& body, const std::vector<row_version>& sent) {
  const auto j = json::parse(body, nullptr, false);
  if (!j.is_object() || !j.contains("stored") || !j["stored"].is_array())
    throw std::runtime_error("the hub's answer has no \"stored\" list");
  std::map<std::int64_t, std::int64_t> version_of(sent.begin(), sent.end());
  batch_answer a;
  for (const auto& id : j["stored"]) {
    if (!id.is_number_integer()) continue;
    const auto it = version_of.find(id.get<std::int64_t>());
    if (it != version_of.end()) a.stored.emplace_back(*it);
  }
  if (j.contains("rejected") && j["rejected"].is_array())
    for (const auto& r : j["rejected"]) {
      if (!r.is_object() || !r.contains("id") || !r["id"].is_number_integer()) continue;
      const auto it = version_of.find(r["id"].get<std::int64_t>());
      if (it == version_of.end()) continue;
      a.rejected.emplace_back(*it);
      a.reasons.push_back(r.contains("error") && r["error"].is_string() ? r["error"].get<std::string>() : "");
    }
  return a;
}

}  // namespace insoled::server::uplink
