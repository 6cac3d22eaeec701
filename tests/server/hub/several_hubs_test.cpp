// Several `insoled hub` processes over one PostgreSQL, as behind a load balancer: they keep no
// state of their own, so failed logins counted at one count at the other: three failures spread
// over two hubs lock the name (and the address, all 127.0.0.1 here) at both, and at a hub started
// afterwards. Counted per process, as before, neither hub would have locked. And the command line
// keeps the last admin as the HTTP route does.
#include <algorithm>
#include <chrono>
#include <memory>
#include <signal.h>

#include <gtest/gtest.h>

#include "tests/server/http/http_test_support.hpp"
#include "tests/server/hub/hub_process.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/loopback_port.hpp"
#include "tests/support/process.hpp"
#include "tests/support/shared_postgres.hpp"

namespace insoled::test {
namespace {

using namespace std::chrono_literals;
namespace bhttp = boost::beast::http;

std::unique_ptr<child_process> start_locking_hub(const std::string& db_url, std::uint16_t port) {
  return start_hub(db_url, port, {"http.login_max_failures=3", "http.login_lockout_s=600"});
}

unsigned login(std::uint16_t port, const std::string& user, const std::string& password) {
  const std::string origin = "http://127.0.0.1:" + std::to_string(port);
  return fetch(port, bhttp::verb::post, "/api/v1/session", {{"Content-Type", "application/json"}, {"Origin", origin}},
               R"({"user":")" + user + R"(","password":")" + password + R"("})")
      .status;
}

TEST(several_hubs, share_the_failed_login_limiter_through_postgresql) {
  shared_postgres();
  const auto db_url = fresh_database();
  for (const char* name : {"dr-a", "dr-b"}) {
    const auto r =
        run_insoled({"hub", "user", "add", name, "--role", "clinician", "--set", "hub.database_url=" + db_url},
                    std::string(name) + "-password\n");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const std::uint16_t port_a = free_loopback_port(), port_b = free_loopback_port();
  auto a = start_locking_hub(db_url, port_a);
  auto b = start_locking_hub(db_url, port_b);
  EXPECT_EQ(login(port_a, "dr-a", "dr-a-password"), 200u);
  EXPECT_EQ(login(port_b, "dr-a", "dr-a-password"), 200u);
  // Failures spread over both hubs add up: the third locks the name at both, right password or not.
  EXPECT_EQ(login(port_a, "dr-b", "wrong-1"), 401u);
  EXPECT_EQ(login(port_b, "dr-b", "wrong-2"), 401u);
  EXPECT_EQ(login(port_a, "dr-b", "wrong-3"), 401u);
  EXPECT_EQ(login(port_b, "dr-b", "dr-b-password"), 429u);
  EXPECT_EQ(login(port_a, "dr-b", "dr-b-password"), 429u);
  // A hub started now knows it too: the lock is in the database, not in a process.
  b->signal(SIGTERM);
  EXPECT_EQ(b->wait(20s), 0) << b->err();
  b = start_locking_hub(db_url, port_b);
  EXPECT_EQ(login(port_b, "dr-b", "dr-b-password"), 429u);
  for (auto* h : {a.get(), b.get()}) {
    h->signal(SIGTERM);
    EXPECT_EQ(h->wait(20s), 0) << h->err();
  }
}

TEST(hub_command, user_remove_keeps_the_last_admin_as_the_http_route_does) {
  shared_postgres();
  const auto db_url = fresh_database();
  const std::vector<std::string> at{"--set", "hub.database_url=" + db_url};
  auto hub = [&](std::vector<std::string> args, const std::string& in = {}) {
    args.insert(args.end(), at.begin(), at.end());
    return run_insoled(args, in);
  };
  ASSERT_EQ(hub({"hub", "user", "add", "root", "--role", "admin"}, "root-password\n").exit_code, 0);
  ASSERT_EQ(hub({"hub", "user", "add", "dr-a", "--role", "clinician"}, "dr-a-password\n").exit_code, 0);
  const auto last = hub({"hub", "user", "remove", "root"});
  EXPECT_EQ(last.exit_code, 1);
  EXPECT_NE(last.err.find("is the only admin"), std::string::npos) << last.err;
  EXPECT_EQ(std::count(last.err.begin(), last.err.end(), '\n'), 1) << last.err;
  const auto unknown = hub({"hub", "user", "remove", "nobody"});
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_NE(unknown.err.find("no user 'nobody'"), std::string::npos) << unknown.err;
  EXPECT_EQ(hub({"hub", "user", "remove", "dr-a"}).exit_code, 0);
  const auto left = hub({"hub", "user", "list"});
  EXPECT_NE(left.out.find("root"), std::string::npos) << left.out;
  EXPECT_EQ(left.out.find("dr-a"), std::string::npos) << left.out;
}

}  // namespace
}  // namespace insoled::test
