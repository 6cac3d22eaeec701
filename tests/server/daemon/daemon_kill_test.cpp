// Power loss: `kill -9` of a real `insoled run` during ingest, many times over one database. Every
// committed episode stays intact, the file passes PRAGMA integrity_check, the uplink's outbox
// holds exactly the stored records (the hub is unreachable, so nothing leaves it), and the episode
// in progress at each kill comes back, on the next start, closed at its last stored sample and
// marked cut short, having lost at most the checkpoint interval.
//
// Rounds: 5 in the suite; INSOLED_FAULT_ROUNDS=50 for the figure of RELIABILITY.md.
#include <chrono>
#include <cstdlib>
#include <signal.h>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "db/episode_store.hpp"
#include "db/statement.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/loopback_port.hpp"
#include "tests/support/temp_dir.hpp"

using namespace insoled;
using namespace std::chrono_literals;

namespace {

struct episode_key {
  int state;
  double start_t_s, end_t_s;
  long steps;
  bool cut_short;
  friend bool operator==(const episode_key&, const episode_key&) = default;
};

std::vector<episode_key> committed(const std::string& path) {
  db::store_options o;
  o.read_only = true;
  db::episode_store store(path, o);
  EXPECT_EQ(store.db().pragma("integrity_check"), "ok");
  // The outbox is filled by triggers in the storing transaction: a kill can never leave a stored
  // episode without its outbox row, or a row for an episode that is not stored.
  db::statement orphans(
      store.db(), "SELECT count(*) FROM outbox WHERE kind = 0 AND item_key NOT IN (SELECT start_t_s FROM episodes)");
  EXPECT_TRUE(orphans.step());
  EXPECT_EQ(orphans.column_int64(0), 0) << "outbox rows without their episode";
  db::statement unqueued(
      store.db(), "SELECT count(*) FROM episodes WHERE start_t_s NOT IN (SELECT item_key FROM outbox WHERE kind = 0)");
  EXPECT_TRUE(unqueued.step());
  EXPECT_EQ(unqueued.column_int64(0), 0) << "stored episodes missing from the outbox";
  std::vector<episode_key> out;
  for (const auto& e : store.episodes_between(0, 1e12))
    out.push_back({static_cast<int>(e.st), e.start_t_s, e.end_t_s, e.steps, e.cut_short});
  return out;
}

// Waits (bounded) until the running daemon has checkpointed an episode in progress that reaches
// past `after_t_s`; returns its end, or nullopt when the bound ran out.
std::optional<double> wait_for_checkpoint(const std::string& path, double after_t_s, std::chrono::seconds bound) {
  const auto deadline = std::chrono::steady_clock::now() + bound;
  while (std::chrono::steady_clock::now() < deadline) {
    try {
      db::store_options o;
      o.read_only = true;
      db::episode_store store(path, o);
      if (const auto e = store.in_progress(); e && e->end_t_s > after_t_s) return e->end_t_s;
    } catch (const std::exception&) {
      // Not created yet by the daemon's storage thread: keep waiting.
    }
    std::this_thread::sleep_for(50ms);  // poll interval of the condition, not a wait for it
  }
  return std::nullopt;
}

double now_s() { return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count(); }

int fault_rounds() {
  const char* text = std::getenv("INSOLED_FAULT_ROUNDS");
  const int n = text ? std::atoi(text) : 5;
  return n < 1 ? 5 : n > 500 ? 500 : n;
}

}  // namespace

TEST(daemon_kill, kill_9_during_ingest_never_loses_committed_episodes) {
  test::temp_dir dir;
  const std::string db_path = dir.file("insoled.db");
  std::vector<episode_key> before;
  const int rounds = fault_rounds();
  // A hub that is never there: the outbox only fills.
  const std::string hub_url = "http://127.0.0.1:" + std::to_string(test::free_loopback_port());
  for (int round = 0; round < rounds; ++round) {
    test::child_process daemon(test::insoled_argv(
        {"run", "--set", "http.port=0", "--set", "storage.database=" + db_path, "--set",
         "storage.checkpoint_interval_s=0.5", "--set", "source.seed=" + std::to_string(round + 1), "--set",
         "logging.level=info", "--set", "uplink.url=" + hub_url, "--set", "uplink.token=never-sent"}));
    ASSERT_TRUE(daemon.wait_for_stderr("link: up", 30s)) << daemon.err();
    const double started_s = now_s();
    const auto checkpoint_end = wait_for_checkpoint(db_path, started_s + 0.5, 30s);
    ASSERT_TRUE(checkpoint_end.has_value()) << daemon.err();
    daemon.signal(SIGKILL);
    EXPECT_EQ(daemon.wait(10s), 128 + SIGKILL);
    const double killed_s = now_s();

    const auto after = committed(db_path);
    ASSERT_GE(after.size(), before.size());
    for (std::size_t i = 0; i < before.size(); ++i) EXPECT_EQ(after[i], before[i]) << "round " << round;
    // The checkpoint of the killed run is at most the interval (+ the writer's batch delay and
    // the poll) behind the kill.
    EXPECT_LT(killed_s - *checkpoint_end, 5.0);
    before = after;
  }
  // A last start recovers the final run's episode in progress: closed, cut short, nothing lost.
  {
    db::episode_store store(db_path);
    ASSERT_TRUE(store.recovered().has_value());
    EXPECT_TRUE(store.recovered()->cut_short);
    EXPECT_EQ(store.db().pragma("integrity_check"), "ok");
  }
  const auto final_episodes = committed(db_path);
  ASSERT_EQ(final_episodes.size(), before.size() + 1);
  for (std::size_t i = 0; i < before.size(); ++i) EXPECT_EQ(final_episodes[i], before[i]);
  // Every kill but the last was recovered by the next start.
  long cut_short = 0;
  for (const auto& e : final_episodes) cut_short += e.cut_short;
  EXPECT_GE(cut_short, rounds);
}
