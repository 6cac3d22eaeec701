#pragma once
// A test's handles on a running `insoled run` with its server on a free port: an admin's API token
// made in its database before it starts, the port its log announces, its one wearer, and the end
// of a replay.

#include <regex>
#include <signal.h>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/server/http/http_test_support.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/process.hpp"

namespace insoled::test {

// An admin "ops" in the database at `db_path` (created), with an API token: the token.
inline std::string make_admin_token(const std::string& db_path) {
  using namespace std::chrono_literals;
  const auto add = run_insoled({"user", "add", "ops", "--role", "admin", "--set", "storage.database=" + db_path},
                               "running-daemon-password-1\n", 60s);
  EXPECT_EQ(add.exit_code, 0) << add.err;
  const auto token = run_insoled({"token", "create", "--user", "ops", "--set", "storage.database=" + db_path}, {}, 60s);
  EXPECT_EQ(token.exit_code, 0) << token.err;
  return last_line(token.out);
}

// The port of the dashboard the daemon's log announces (0 when it did not within a minute).
inline std::uint16_t dashboard_port(child_process& daemon) {
  using namespace std::chrono_literals;
  EXPECT_TRUE(daemon.wait_for_stderr("dashboard at http://127.0.0.1:", 60s)) << daemon.err();
  std::smatch m;
  static const std::regex re("dashboard at http://127\\.0\\.0\\.1:([0-9]+)/");
  const std::string err = daemon.err();
  return std::regex_search(err, m, re) ? static_cast<std::uint16_t>(std::stoi(m[1])) : 0;
}

// The id of the daemon's one wearer ("" when GET /wearers failed).
inline std::string first_wearer(std::uint16_t port, const std::string& token) {
  const auto r = get(port, "/api/v1/wearers", token);
  EXPECT_EQ(r.status, 200u) << r.body;
  return r.status == 200 ? nlohmann::json::parse(r.body).at("wearers").at(0).at("id").get<std::string>()
                         : std::string();
}

// Waits for the end of the daemon's replay, stops it, and expects a clean exit.
inline void finish_replay(child_process& daemon) {
  using namespace std::chrono_literals;
  ASSERT_TRUE(daemon.wait_for_stderr("link: finished", 90s)) << daemon.err();
  daemon.signal(SIGINT);
  ASSERT_EQ(daemon.wait(30s), 0) << daemon.err();
}

}  // namespace insoled::test
