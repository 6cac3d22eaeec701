// The admin routes and the real auth_service behind the server: tokens made, used, revoked;
// users added and removed; the access log of who read which wearer's data.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/server/http/http_test_support.hpp"

using namespace insoled;
using nlohmann::json;
using bverb = boost::beast::http::verb;

namespace {

test::http_reply call(std::uint16_t port, bverb v, const std::string& target, const std::string& token,
                      const std::string& body = {}) {
  std::map<std::string, std::string> h{{"Authorization", "Bearer " + token}};
  if (!body.empty()) h["Content-Type"] = "application/json";
  return test::fetch(port, v, target, h, body);
}

}  // namespace

TEST(admin, tokens_are_made_used_and_revoked_and_reads_are_logged) {
  test::http_fixture server(test::http_fixture::default_config(), 4, true, true);
  const auto root = server.real_token(true), ann = server.real_token(false);
  EXPECT_EQ(call(server.port(), bverb::get, "/api/v1/tokens", ann).status, 403u);
  auto r = call(server.port(), bverb::post, "/api/v1/tokens", root, R"({"user":"ann","expires_days":30})");
  ASSERT_EQ(r.status, 201u) << r.body;
  const auto made = json::parse(r.body);
  const auto token = made["token"].get<std::string>();
  const auto base = "/api/v1/wearers/" + test::wearer_id;
  EXPECT_EQ(test::get(server.port(), base + "/summaries/daily?format=csv", token).status, 200u);
  r = call(server.port(), bverb::get, "/api/v1/tokens", root);
  EXPECT_EQ(json::parse(r.body)["tokens"].size(), 3u);
  r = call(server.port(), bverb::delete_, "/api/v1/tokens/" + std::to_string(made["id"].get<long>()), root);
  ASSERT_EQ(r.status, 200u) << r.body;
  EXPECT_EQ(test::get(server.port(), base + "/status", token).status, 401u);  // revoked
  EXPECT_EQ(call(server.port(), bverb::delete_, "/api/v1/tokens/999", root).status, 404u);
  EXPECT_EQ(call(server.port(), bverb::delete_, "/api/v1/tokens/x", root).status, 400u);
  r = call(server.port(), bverb::get, "/api/v1/audit", root);
  ASSERT_EQ(r.status, 200u) << r.body;
  bool logged = false;
  const auto log = json::parse(r.body);
  for (const auto& e : log["entries"])
    logged |= e["user"] == "ann" && e["action"] == "summaries/daily" && e["wearer_id"] == test::wearer_id &&
              e["remote_addr"] == "127.0.0.1";
  EXPECT_TRUE(logged) << r.body;
}

TEST(admin, users_are_added_listed_and_removed) {
  test::http_fixture server(test::http_fixture::default_config(), 0, true, true);
  const auto root = server.real_token(true);
  auto r = call(server.port(), bverb::post, "/api/v1/users", root,
                R"({"name":"bob","role":"clinician","password":"bob-password-1"})");
  ASSERT_EQ(r.status, 201u) << r.body;
  EXPECT_EQ(call(server.port(), bverb::post, "/api/v1/users", root,
                 R"({"name":"bob","role":"clinician","password":"bob-password-1"})")
                .status,
            409u);
  EXPECT_EQ(call(server.port(), bverb::post, "/api/v1/users", root,
                 R"({"name":"eve","role":"boss","password":"eve-password-1"})")
                .status,
            400u);
  EXPECT_EQ(
      call(server.port(), bverb::post, "/api/v1/users", root, R"({"name":"eve","role":"clinician","password":"short"})")
          .status,
      400u);
  r = call(server.port(), bverb::get, "/api/v1/users", root);
  EXPECT_EQ(json::parse(r.body)["users"].size(), 3u);
  // Bob logs in with a session (the real Argon2id check), then is removed: his session ends.
  const std::string origin = "http://127.0.0.1:" + std::to_string(server.port());
  r = test::fetch(server.port(), bverb::post, "/api/v1/session",
                  {{"Origin", origin}, {"Content-Type", "application/json"}},
                  R"({"user":"bob","password":"bob-password-1"})");
  ASSERT_EQ(r.status, 200u) << r.body;
  const auto cookie = r.header("set-cookie").substr(0, r.header("set-cookie").find(';'));
  EXPECT_EQ(test::fetch(server.port(), bverb::get, "/api/v1/session", {{"Cookie", cookie}}).status, 200u);
  EXPECT_EQ(call(server.port(), bverb::delete_, "/api/v1/users/bob", root).status, 200u);
  EXPECT_EQ(test::fetch(server.port(), bverb::get, "/api/v1/session", {{"Cookie", cookie}}).status, 401u);
  EXPECT_EQ(call(server.port(), bverb::delete_, "/api/v1/users/root", root).status, 409u);  // the last admin
  EXPECT_EQ(call(server.port(), bverb::put, "/api/v1/users", root, "{}").status, 405u);
}
