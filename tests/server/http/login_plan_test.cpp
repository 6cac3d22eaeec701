// A login's body is parsed once (request_handler::plan, server/http/request_handler.hpp): where the
// session routes it (the worker, or at once for a locked-out user or a malformed body), and the
// login that handle() then does with that same parse. The answers over a real socket are in
// api_test (malformed_logins_get_their_exact_400) and slow_request_test.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "server/http/request_handler.hpp"
#include "tests/server/http/http_test_support.hpp"

namespace insoled::test {
namespace {

namespace bhttp = boost::beast::http;
using server::http::parse_login_body;

server::http::request login_request(const std::string& body) {
  server::http::request req(bhttp::verb::post, "/api/v1/session", 11);
  req.set(bhttp::field::host, "insoled.test");
  req.set(bhttp::field::origin, "http://insoled.test");
  req.set(bhttp::field::content_type, "application/json");
  req.body() = body;
  req.prepare_payload();
  return req;
}

TEST(login_body, takes_the_user_and_password_or_names_the_field_at_fault) {
  const auto ok = parse_login_body(R"({"user":"ann","password":"pw","remember":true})");
  EXPECT_FALSE(ok.error);
  EXPECT_EQ(ok.user, "ann");
  EXPECT_EQ(ok.password, "pw");
  for (const auto& [body, detail] : std::vector<std::pair<std::string, std::string>>{
           {"", "body: must be a JSON object"},
           {"[1]", "body: must be a JSON object"},
           {R"({"password":"pw"})", "user: must be a string"},
           {R"({"user":["ann"],"password":"pw"})", "user: must be a string"},
           {R"({"user":"ann"})", "password: must be a string"},
           {R"({"user":"ann","password":1})", "password: must be a string"}}) {
    const auto b = parse_login_body(body);
    ASSERT_TRUE(b.error) << body;
    EXPECT_EQ(b.error->status, bhttp::status::bad_request) << body;
    EXPECT_EQ(b.error->error, "bad_parameter") << body;
    EXPECT_EQ(b.error->detail, detail) << body;
    EXPECT_TRUE(b.user.empty() && b.password.empty()) << body;
  }
}

class login_plan : public ::testing::Test {
 protected:
  config::http_config cfg;
  fake_gate gate;
  server::http::wearer_list wearers;
  server::http::request_handler handler{cfg, wearers, &gate, "test", [] { return 1.8e9; }};
};

TEST_F(login_plan, the_planned_body_is_the_one_logged_in_with) {
  auto req = login_request(R"({"user":"ann","password":"ann-password"})");
  const auto plan = handler.plan(req, "127.0.0.1");
  EXPECT_TRUE(plan.needs_worker);
  ASSERT_TRUE(plan.login);
  EXPECT_EQ(plan.login->user, "ann");
  // handle() logs in with the plan's parse, not the body's text: the body is not read again.
  req.body() = "not json";
  const auto res = handler.handle(req, "127.0.0.1", &*plan.login);
  ASSERT_EQ(res.result_int(), 200u) << res.body().text();
  EXPECT_EQ(nlohmann::json::parse(res.body().text())["user"], "ann");
  // Without a plan, handle() parses the body itself.
  EXPECT_EQ(handler.handle(req, "127.0.0.1").result_int(), 400u);
}

TEST_F(login_plan, a_malformed_or_locked_out_login_is_answered_at_once) {
  gate.locked_users = {"mallory"};
  const auto locked = login_request(R"({"user":"mallory","password":"guess"})");
  auto plan = handler.plan(locked, "127.0.0.1");
  EXPECT_FALSE(plan.needs_worker);
  ASSERT_TRUE(plan.login);
  EXPECT_EQ(handler.handle(locked, "127.0.0.1", &*plan.login).result_int(), 429u);
  const auto malformed = login_request(R"({"user":"ann"})");
  plan = handler.plan(malformed, "127.0.0.1");
  EXPECT_FALSE(plan.needs_worker);
  ASSERT_TRUE(plan.login && plan.login->error);
  const auto res = handler.handle(malformed, "127.0.0.1", &*plan.login);
  EXPECT_EQ(res.result_int(), 400u);
  EXPECT_EQ(nlohmann::json::parse(res.body().text())["detail"], "password: must be a string");
  // Other requests: only an admin's user changes go to the worker, with no body parsed here.
  server::http::request users(bhttp::verb::post, "/api/v1/users", 11);
  plan = handler.plan(users, "127.0.0.1");
  EXPECT_TRUE(plan.needs_worker);
  EXPECT_FALSE(plan.login);
  server::http::request get(bhttp::verb::get, "/api/v1/session", 11);
  plan = handler.plan(get, "127.0.0.1");
  EXPECT_FALSE(plan.needs_worker);
  EXPECT_FALSE(plan.login);
}

}  // namespace
}  // namespace insoled::test
