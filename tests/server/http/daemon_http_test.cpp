// `insoled run` as a process with its server on: the log names the dashboard's URL, /health
// answers on it, the wearer id made on first start stays across restarts, and the stop is bounded.
#include <regex>
#include <signal.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/server/http/http_test_support.hpp"
#include "tests/support/child_process.hpp"

using namespace insoled;
using namespace std::chrono_literals;

namespace {

struct started {
  std::uint16_t port = 0;
  std::string wearer;
};

started wait_for_dashboard(test::child_process& daemon) {
  started s;
  // The log writes each line whole: once "dashboard at" shows, its URL is there too.
  if (!daemon.wait_for_stderr("dashboard at", 30s)) return s;
  std::smatch m;
  static const std::regex re("wearer ([0-9a-f]+) \\(wearer\\); dashboard at http://127\\.0\\.0\\.1:([0-9]+)/");
  const std::string err = daemon.err();
  if (std::regex_search(err, m, re)) {
    s.wearer = m[1];
    s.port = static_cast<std::uint16_t>(std::stoi(m[2]));
  }
  return s;
}

}  // namespace

TEST(daemon_http, run_serves_health_on_the_logged_url_and_keeps_the_wearer_id) {
  test::temp_dir dir;
  const auto db = dir.file("insoled.db");
  std::string first_id;
  for (int round = 0; round < 2; ++round) {
    test::child_process daemon(
        test::insoled_argv({"run", "--set", "http.port=0", "--set", "storage.database=" + db, "--set",
                            "http.web_root=" + std::string(INSOLED_SOURCE_DIR) + "/web"}));
    const auto s = wait_for_dashboard(daemon);
    ASSERT_NE(s.port, 0) << daemon.err();
    const auto health = test::get(s.port, "/api/v1/health", "");
    EXPECT_EQ(health.status, 200u);
    EXPECT_EQ(nlohmann::json::parse(health.body)["status"], "ok");
    EXPECT_EQ(test::get(s.port, "/", "").status, 200u);
    EXPECT_EQ(test::get(s.port, "/api/v1/wearers/" + s.wearer + "/status", "").status, 401u);
    // First start: admin with a random password, printed once with the URL (right after the
    // URL line, before the link comes up); it logs in.
    daemon.wait_for_stderr(round == 0 ? "log in as admin" : "link: up", 30s);
    std::smatch m;
    const std::string err = daemon.err();
    const bool printed = std::regex_search(
        err, m, std::regex("dashboard: http://127\\.0\\.0\\.1:[0-9]+/ .* log in as admin with password ([^ \n]+)"));
    if (round == 0) {
      first_id = s.wearer;
      ASSERT_TRUE(printed) << err;
      const std::string origin = "http://127.0.0.1:" + std::to_string(s.port);
      const auto login = test::fetch(s.port, boost::beast::http::verb::post, "/api/v1/session",
                                     {{"Origin", origin}, {"Content-Type", "application/json"}},
                                     nlohmann::json{{"user", "admin"}, {"password", m[1].str()}}.dump());
      ASSERT_EQ(login.status, 200u) << login.body;
      const auto cookie = login.header("set-cookie").substr(0, login.header("set-cookie").find(';'));
      const auto wearers = test::fetch(s.port, boost::beast::http::verb::get, "/api/v1/wearers", {{"Cookie", cookie}});
      EXPECT_EQ(wearers.status, 200u) << wearers.body;
      EXPECT_NE(wearers.body.find(s.wearer), std::string::npos);
      // The status's two lags are the running pipeline's: the post-filter's hold-back, and the
      // longest wait, when the default model's step veto holds a pause (docs/api.md).
      const auto status = test::fetch(s.port, boost::beast::http::verb::get, "/api/v1/wearers/" + s.wearer + "/status",
                                      {{"Cookie", cookie}});
      ASSERT_EQ(status.status, 200u) << status.body;
      const auto doc = nlohmann::json::parse(status.body);
      EXPECT_GT(doc["lag_s"].get<double>(), 0.1) << status.body;
      EXPECT_GT(doc["max_lag_s"].get<double>(), doc["lag_s"].get<double>() + 1.0) << status.body;
      EXPECT_LT(doc["max_lag_s"].get<double>(), doc["lag_s"].get<double>() + 5.0) << status.body;
    } else {
      EXPECT_EQ(s.wearer, first_id);
      EXPECT_FALSE(printed) << "the password is printed on the first start only";
    }
    EXPECT_EQ(s.wearer.size(), 16u);
    daemon.signal(SIGTERM);
    EXPECT_EQ(daemon.wait(20s), 0) << daemon.err();
  }
}
