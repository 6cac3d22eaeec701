#include "server/hub/ingest_handler.hpp"

#include <vector>

#include <nlohmann/json.hpp>

#include "db/postgres/hub_records.hpp"
#include "db/postgres/pg_transaction.hpp"
#include "server/http/api_error.hpp"
#include "server/records/record_json.hpp"

namespace insoled::server::hub {

namespace {

using http::beast_http::status;
using nlohmann::json;

struct parsed_batch {
  std::vector<core::episode> episodes;
  std::vector<core::gap> gaps;
  std::vector<core::daily_summary> summaries;
  std::vector<std::int64_t> stored;
  json rejected = json::array();
  bool has_in_progress = false;
  std::optional<core::episode> in_progress;
  std::optional<db::pg::status_row> status;
};

std::optional<std::string> string_at(const json& j, const json::json_pointer& p) {
  if (!j.contains(p)) return std::nullopt;
  const auto& v = j.at(p);
  if (!v.is_string() || v.get<std::string>().size() > 64) return std::nullopt;
  return v.get<std::string>();
}

parsed_batch parse(const json& body, const std::string& wearer_id, std::size_t max_items, double now_s) {
  if (!body.is_object()) throw http::bad_parameter("body", "must be a JSON object");
  parsed_batch b;
  const auto items = body.find("items");
  if (items != body.end()) {
    if (!items->is_array()) throw http::bad_parameter("items", "must be an array");
    if (items->size() > max_items)
      throw http::api_error(status::payload_too_large, "too_many_items",
                            "at most " + std::to_string(max_items) + " items per request (hub.max_batch_items)");
    for (const auto& item : *items) {
      if (!item.is_object() || !item.contains("id") || !item["id"].is_number_integer())
        throw http::bad_parameter("items", "every item needs an integer id");
      const auto id = item["id"].get<std::int64_t>();
      try {
        if (item.contains("episode"))
          b.episodes.push_back(records::episode_from_json(item["episode"]));
        else if (item.contains("gap"))
          b.gaps.push_back(records::gap_from_json(item["gap"]));
        else if (item.contains("summary"))
          b.summaries.push_back(records::summary_from_json(item["summary"]));
        else
          throw records::record_error("item: expected an episode, a gap or a summary");
        b.stored.push_back(id);
      } catch (const records::record_error& e) {
        b.rejected.push_back({{"id", id}, {"error", e.what()}});
      }
    }
  }
  if (const auto p = body.find("in_progress"); p != body.end()) {
    b.has_in_progress = true;
    if (!p->is_null()) {
      try {
        b.in_progress = records::episode_from_json(*p);
      } catch (const records::record_error& e) {
        throw http::bad_parameter("in_progress", e.what());
      }
    }
  }
  if (const auto s = body.find("status"); s != body.end()) {
    if (!s->is_object()) throw http::bad_parameter("status", "must be an object");
    db::pg::status_row row;
    row.wearer_id = wearer_id;
    row.received_t_s = now_s;
    const auto sent = body.find("sent_t_s");
    row.sent_t_s = sent != body.end() && sent->is_number() ? sent->get<double>() : now_s;
    row.link = string_at(*s, json::json_pointer("/link/state")).value_or("unknown");
    row.state = string_at(*s, json::json_pointer("/current/state"));
    if (s->contains(json::json_pointer("/current/t_s")) && s->at(json::json_pointer("/current/t_s")).is_number())
      row.last_sample_t_s = s->at(json::json_pointer("/current/t_s")).get<double>();
    row.status_json = s->dump();
    b.status = std::move(row);
  }
  return b;
}

}  // namespace

http::response ingest_handler::handle(const http::request& req, const http::caller& who, std::string_view,
                                      double now_s) {
  if (req[http::beast_http::field::content_type].substr(0, 16) != "application/json")
    throw http::bad_parameter("Content-Type", "must be application/json");
  const auto body = json::parse(req.body(), nullptr, false);
  if (body.is_discarded()) throw http::bad_parameter("body", "is not JSON");
  const auto& wearer = who.device_wearer_id;
  auto b = parse(body, wearer, max_items_, now_s);
  try {
    pool_.with([&](db::pg::connection& c) {
      db::pg::transaction tx(c);
      db::pg::upsert_episodes(c, wearer, b.episodes);
      db::pg::upsert_gaps(c, wearer, b.gaps);
      db::pg::upsert_summaries(c, wearer, b.summaries);
      if (b.has_in_progress) db::pg::put_in_progress(c, wearer, b.in_progress);
      if (b.status) db::pg::put_status(c, *b.status);
      tx.commit();
      return 0;
    });
  } catch (const std::exception& e) {
    http::api_error err(status::service_unavailable, "store_unavailable",
                        std::string("the hub cannot store the batch now: ") + e.what());
    err.retry_after_s = 1;
    throw err;
  }
  json answer = {{"wearer_id", wearer}, {"stored", b.stored}, {"rejected", std::move(b.rejected)}};
  auto res = http::make_response(req, status::ok, http::json_text(answer), "application/json");
  res.set(http::beast_http::field::cache_control, "no-store");
  return res;
}

}  // namespace insoled::server::hub
