// The responses' body (server/http/text_body.hpp): its own text or a text shared with a cache, written
// the same; the cached summaries answer and the dashboard's cached files go out shared, not copied
// into each response. Through request_handler, over a real SQLite file of 30 days.
#include <memory>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "db/episode_store.hpp"
#include "db/reader_pool.hpp"
#include "server/http/request_handler.hpp"
#include "server/link/status_board.hpp"
#include "tests/server/http/http_test_support.hpp"
#include "tests/support/summary_days.hpp"
#include "tests/support/temp_dir.hpp"

namespace insoled::test {
namespace {

namespace bhttp = boost::beast::http;

std::string wire(const server::http::response& res) {
  std::ostringstream out;
  out << res;
  return out.str();
}

TEST(text_body, own_and_shared_text_are_written_alike_and_the_shared_one_outlives_its_cache) {
  server::http::request req(bhttp::verb::get, "/", 11);
  const std::string text = R"({"days":[1,2,3]})";
  const auto own = server::http::make_response(req, bhttp::status::ok, text, "application/json");
  auto cached = std::make_shared<const std::string>(text);
  const auto* stored = cached->data();
  const auto shared = server::http::make_response(req, bhttp::status::ok, cached, "application/json");
  cached.reset();  // the cache lets go (its entry expired): the response still holds the text
  EXPECT_EQ(shared.body().text().data(), stored);
  EXPECT_EQ(shared[bhttp::field::content_length], std::to_string(text.size()));
  EXPECT_EQ(wire(shared), wire(own));
  EXPECT_NE(wire(shared).find("\r\n\r\n" + text), std::string::npos);
}

class shared_answers : public ::testing::Test {
 protected:
  static constexpr double now_s = 1.8e9;
  temp_dir dir;
  std::string db_path = dir.file("shared.db");
  config::http_config cfg = [] {
    auto c = http_fixture::default_config();
    c.summaries_cache_s = 60;  // the answer cache on, longer than the test
    return c;
  }();
  fake_gate gate;
  std::unique_ptr<db::reader_pool> readers;
  server::status_board board{now_s - 100, "test source", "ann"};
  server::http::wearer_list wearers;
  std::unique_ptr<server::http::request_handler> handler;

  void SetUp() override {
    {
      db::episode_store store(db_path);
      store_thirty_summary_days(store.db(), now_s);
    }
    readers = std::make_unique<db::reader_pool>(db_path);
    wearers.push_back({.id = wearer_id, .name = "W", .group = "patient", .status = &board, .store = readers.get()});
    handler = std::make_unique<server::http::request_handler>(cfg, wearers, &gate, "test", [] { return now_s; });
  }

  server::http::response get(const std::string& target) {
    server::http::request req(bhttp::verb::get, target, 11);
    req.set(bhttp::field::authorization, "Bearer " + clinician_token);
    req.set(bhttp::field::accept_encoding, "gzip");
    auto res = handler->handle(req, "127.0.0.1");
    EXPECT_EQ(res.result_int(), 200u) << target << ": " << res.body().text();
    return res;
  }
};

TEST_F(shared_answers, the_cached_summaries_answer_is_shared_by_the_responses) {
  const auto first = get("/api/v1/wearers/" + wearer_id + "/summaries/daily");
  const auto second = get("/api/v1/wearers/" + wearer_id + "/summaries/daily");
  ASSERT_GT(first.body().size(), 10000u);
  EXPECT_EQ(second.body().text().data(), first.body().text().data());  // one text, not two copies
  EXPECT_EQ(wire(second), wire(first));
  EXPECT_EQ(nlohmann::json::parse(second.body().text())["days"].size(), 30u);
  // Another range is another answer.
  const auto other = get("/api/v1/wearers/" + wearer_id + "/summaries/daily?from=2026-01-01&to=2026-01-31");
  EXPECT_NE(other.body().text().data(), first.body().text().data());
}

TEST_F(shared_answers, a_file_of_the_dashboard_is_sent_from_its_cache) {
  const auto first = get("/index.html");
  const auto second = get("/index.html");
  ASSERT_GT(first.body().size(), 0u);
  EXPECT_EQ(second.body().text().data(), first.body().text().data());
  EXPECT_EQ(second.body().text(), first.body().text());
  EXPECT_EQ(first[bhttp::field::content_length], std::to_string(first.body().size()));
}

}  // namespace
}  // namespace insoled::test
