// Logins (Argon2id, ~0.2 s of CPU each) run on the server's slow_worker, not on its one I/O
// thread: while a login is inside the gate, /health and the API are still answered; when the
// worker's queue is full, a login is refused at once with 503 and Retry-After. The test's gate
// holds every login until the test lets it go, so nothing here depends on timing.
#include <condition_variable>
#include <future>
#include <mutex>
#include <set>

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

test::http_reply login(std::uint16_t port, const std::string& user = "ann") {
  return test::fetch(port, bhttp::verb::post, "/api/v1/session",
                     {{"Origin", "http://127.0.0.1:" + std::to_string(port)}, {"Content-Type", "application/json"}},
                     R"({"user":")" + user + R"(","password":"ann-password"})");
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

// One login running on the only worker, one waiting in its one-place queue.
struct full_worker {
  test::http_fixture server;
  login_latch latch;
  std::future<test::http_reply> running, waiting;

  // `locked_users`: the gate's (fake_gate::locked_users), set before any request.
  explicit full_worker(std::set<std::string, std::less<>> locked_users = {}) : server(config(), 0, false) {
    server.gate().locked_users = std::move(locked_users);
    server.gate().on_login = [this] { latch.hold(); };
    running = std::async(std::launch::async, [this] { return login(server.port()); });
    EXPECT_TRUE(latch.wait_entered(1));
    waiting = std::async(std::launch::async, [this] { return login(server.port()); });
    // Waits (with a deadline) until the second login is in the queue.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (server.server().slow_requests() < 2 && std::chrono::steady_clock::now() < deadline)
      std::this_thread::yield();
    EXPECT_EQ(server.server().slow_requests(), 2u);
  }
  ~full_worker() { latch.release(); }
  static config::http_config config() {
    auto cfg = test::http_fixture::default_config();
    cfg.password_threads = 1;
    cfg.password_queue = 1;
    return cfg;
  }
};

TEST(slow_requests, a_full_queue_answers_503_with_retry_after) {
  full_worker w;
  const auto refused = login(w.server.port());
  EXPECT_EQ(refused.status, 503u) << refused.body;
  EXPECT_EQ(refused.header("retry-after"), "1");
  EXPECT_EQ(nlohmann::json::parse(refused.body)["error"], "busy");
  w.latch.release();
  EXPECT_EQ(w.running.get().status, 200u);
  EXPECT_EQ(w.waiting.get().status, 200u);
}

// A login the limiter refuses anyway is answered on the I/O thread: a flood of them gets 429, not
// 503, and takes no place in the workers' queue ahead of a legitimate login.
TEST(slow_requests, a_locked_out_login_gets_429_at_once_even_when_the_workers_are_full) {
  full_worker w({"mallory"});
  for (int i = 0; i < 5; ++i) {
    const auto refused = login(w.server.port(), "mallory");
    EXPECT_EQ(refused.status, 429u) << refused.body;
    EXPECT_EQ(refused.header("retry-after"), "30");
    EXPECT_EQ(nlohmann::json::parse(refused.body)["error"], "rate_limited");
  }
  EXPECT_EQ(w.server.server().slow_requests(), 2u);  // still the two held ones only
  w.latch.release();
  EXPECT_EQ(w.running.get().status, 200u);
  EXPECT_EQ(w.waiting.get().status, 200u);
  EXPECT_EQ(w.latch.entered, 2);  // mallory's attempts never reached a worker
}
