// Logins (Argon2id, ~0.2 s of CPU each) run on the server's slow_worker, not on its one I/O
// thread: while a login is inside the gate, /health and the API are still answered; when the
// worker's queue is full, a login is refused at once with 503 and Retry-After. The test's gate
// holds every login until the test lets it go, so nothing here depends on timing.
#include <condition_variable>
#include <future>
#include <mutex>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/server/http/http_test_support.hpp"

using namespace insoled;
namespace bhttp = boost::beast::http;

namespace {

// Holds the logins that reach the gate until release(); counts them.
struct login_latch {
  std::mutex m;
  std::condition_variable cv;
  int entered = 0;
  bool released = false;

  void hold() {
    std::unique_lock lock(m);
    ++entered;
    cv.notify_all();
    cv.wait_for(lock, std::chrono::seconds(30), [&] { return released; });
  }
  bool wait_entered(int n) {
    std::unique_lock lock(m);
    return cv.wait_for(lock, std::chrono::seconds(30), [&] { return entered >= n; });
  }
  void release() {
    std::lock_guard lock(m);
    released = true;
    cv.notify_all();
  }
};

test::http_reply login(std::uint16_t port) {
  return test::fetch(port, bhttp::verb::post, "/api/v1/session",
                     {{"Origin", "http://127.0.0.1:" + std::to_string(port)}, {"Content-Type", "application/json"}},
                     R"({"user":"ann","password":"ann-password"})");
}

}  // namespace

TEST(slow_requests, other_requests_are_answered_while_a_login_runs) {
  test::http_fixture server(test::http_fixture::default_config(), 0, true);  // one I/O thread
  login_latch latch;
  server.gate().on_login = [&] { latch.hold(); };
  auto pending = std::async(std::launch::async, [&] { return login(server.port()); });
  ASSERT_TRUE(latch.wait_entered(1)) << "the login never reached the gate";
  // The login is inside the gate now, on the worker: the I/O thread still answers.
  EXPECT_EQ(test::get(server.port(), "/api/v1/health", "").status, 200u);
  EXPECT_EQ(test::get(server.port(), "/api/v1/wearers").status, 200u);
  EXPECT_EQ(test::get(server.port(), "/api/v1/wearers/" + test::wearer_id + "/summaries/daily").status, 200u);
  EXPECT_EQ(server.server().slow_requests(), 1u);
  latch.release();
  const auto r = pending.get();
  EXPECT_EQ(r.status, 200u) << r.body;
  EXPECT_NE(r.header("set-cookie").find("insoled_session="), std::string::npos);
}

TEST(slow_requests, a_full_queue_answers_503_with_retry_after) {
  auto cfg = test::http_fixture::default_config();
  cfg.password_threads = 1;
  cfg.password_queue = 1;
  test::http_fixture server(cfg, 0, false);
  login_latch latch;
  server.gate().on_login = [&] { latch.hold(); };
  auto running = std::async(std::launch::async, [&] { return login(server.port()); });
  ASSERT_TRUE(latch.wait_entered(1));
  auto waiting = std::async(std::launch::async, [&] { return login(server.port()); });
  // Waits (with a deadline) until the second login is in the queue.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (server.server().slow_requests() < 2 && std::chrono::steady_clock::now() < deadline) std::this_thread::yield();
  ASSERT_EQ(server.server().slow_requests(), 2u);
  const auto refused = login(server.port());
  EXPECT_EQ(refused.status, 503u) << refused.body;
  EXPECT_EQ(refused.header("retry-after"), "1");
  EXPECT_EQ(nlohmann::json::parse(refused.body)["error"], "busy");
  latch.release();
  EXPECT_EQ(running.get().status, 200u);
  EXPECT_EQ(waiting.get().status, 200u);
}
