// `insoled run` as a process: bad configurations stop the start with their one line; on a pty
// fed by `insoled simulate stream` and on the built-in simulator it classifies until SIGTERM or
// SIGINT and then stops cleanly.
#include <filesystem>
#include <fstream>
#include <pty.h>
#include <regex>
#include <signal.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "config/model_file.hpp"
#include "tests/server/daemon/daemon_log.hpp"
#include "tests/server/link/link_harness.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/process.hpp"

using namespace insoled;
using test::classified_in;
using namespace std::chrono_literals;

namespace {

std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("insoled_run_test_" + std::to_string(::getpid()) + "_" + name);
}

// A model file the daemon can load (the hand-made TAM model of the link tests).
struct model_file {
  std::filesystem::path path = temp_path("model.json");
  model_file() { config::save_model(test::test_model(), path.string()); }
  ~model_file() { std::filesystem::remove(path); }
};

}  // namespace

TEST(run_command, a_bad_value_stops_the_start_with_one_exact_line) {
  const auto r = test::run_insoled({"run", "--set", "wearer.height_m=17"}, {}, 30s);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "config: wearer.height_m must be between 0.5 and 2.5, got 17\n");
}

TEST(run_command, a_bad_file_stops_the_start_with_one_exact_line) {
  const auto path = temp_path("bad.json");
  std::ofstream(path) << R"({"source": {"kind": "serial", "path": "/dev/rfcomm0", "speed": 9600}})";
  const auto r = test::run_insoled({"run", "--config", path.string()}, {}, 30s);
  std::filesystem::remove(path);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err,
            "config: unknown key source.speed (allowed in source: kind, path, host, port, baud, "
            "format, replay_speed, replay_start, replay_loop, seed, faults, silence_timeout_s, backoff_initial_s, "
            "backoff_max_s)\n");
}

TEST(run_command, a_database_that_cannot_be_opened_stops_the_start_with_one_exact_line) {
  const auto r = test::run_insoled({"run", "--set", "storage.database=/nonexistent/dir/c.db"}, {}, 30s);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err,
            "insoled run: cannot open or create storage.database: open /nonexistent/dir/c.db: unable to open "
            "database file\n");
}

TEST(run_command, a_missing_model_file_stops_the_start_with_one_line) {
  const auto r = test::run_insoled({"run", "--set", "classifier.model=/nonexistent/model.json"}, {}, 30s);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("/nonexistent/model.json"), std::string::npos) << r.err;
}

TEST(run_command, classifies_a_pty_fed_by_simulate_stream_and_stops_on_sigterm) {
  model_file model;
  int master = -1, slave = -1;
  ASSERT_EQ(::openpty(&master, &slave, nullptr, nullptr, nullptr), 0);
  const std::string slave_path = ::ttyname(slave);

  const auto database = temp_path("pty.db");
  test::child_process daemon(
      test::insoled_argv({"run", "--set", "http.port=0", "--set", "source.kind=serial", "--set",
                          "source.path=" + slave_path, "--set", "classifier.model=" + model.path.string(), "--set",
                          "classifier.method=tam", "--set", "storage.database=" + database.string()}));
  ASSERT_TRUE(daemon.wait_for_stderr("link: opened", 20s)) << daemon.err();
  // The simulated insole writes to the pty's master, as the Bluetooth stack does for rfcomm.
  test::child_process insole(test::insoled_argv({"simulate", "stream", "--to", "-", "--speed", "5"}), master);
  ASSERT_TRUE(daemon.wait_for_stderr("link: up", 20s)) << daemon.err();
  insole.signal(SIGTERM);
  EXPECT_EQ(insole.wait(20s), 0) << insole.err();
  daemon.signal(SIGTERM);
  EXPECT_EQ(daemon.wait(20s), 0) << daemon.err();
  ::close(master);
  ::close(slave);
  EXPECT_NE(daemon.err().find("SIGTERM, stopping"), std::string::npos) << daemon.err();
  EXPECT_GT(classified_in(daemon.err()), 0u) << daemon.err();
  EXPECT_EQ(daemon.err().find("\033["), std::string::npos) << "colour codes on a pipe";
  // The episode in progress was closed and stored at the stop.
  EXPECT_TRUE(std::filesystem::exists(database));
  std::smatch m;
  ASSERT_TRUE(std::regex_search(daemon.err(), m, std::regex("storage: ([0-9]+) of ([0-9]+) items committed")))
      << daemon.err();
  EXPECT_GT(std::stoull(m[1]), 0u);
  EXPECT_EQ(m[1], m[2]);
  for (const auto* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(database.string() + suffix);
}

TEST(run_command, runs_the_built_in_simulator_with_the_default_model_and_stops_on_sigint) {
  // Everything default (simulated day, ANN of models/healthy.json) but the database.
  test::child_process daemon(test::insoled_argv({"run", "--set", "http.port=0", "--set", "storage.database="}));
  ASSERT_TRUE(daemon.wait_for_stderr("link: up", 20s)) << daemon.err();
  EXPECT_NE(daemon.err().find("source simulated day"), std::string::npos) << daemon.err();
  EXPECT_NE(daemon.err().find("classifier ann (model "), std::string::npos) << daemon.err();
  EXPECT_NE(daemon.err().find("models/healthy.json"), std::string::npos) << daemon.err();
  daemon.signal(SIGINT);
  EXPECT_EQ(daemon.wait(20s), 0) << daemon.err();
  EXPECT_GT(classified_in(daemon.err()), 0u) << daemon.err();
}

TEST(run_command, a_second_run_on_the_same_database_is_refused_with_one_line_and_the_first_keeps_running) {
  const auto database = temp_path("twice.db");
  const std::vector<std::string> args{"run", "--set", "http.port=0", "--set", "storage.database=" + database.string()};
  test::child_process first(test::insoled_argv(args));
  ASSERT_TRUE(first.wait_for_stderr("link: up", 20s)) << first.err();

  const auto second = test::run_insoled(args, {}, 30s);
  EXPECT_EQ(second.exit_code, 1);
  EXPECT_EQ(second.err, "insoled run: storage.database " + database.string() +
                            " is in use by another insoled run (pid " + std::to_string(first.pid()) + ")\n");

  first.signal(SIGINT);
  EXPECT_EQ(first.wait(20s), 0) << first.err();
  // The lock ends with its holder: the next run starts (kill -9 is covered by daemon_kill).
  test::child_process next(test::insoled_argv(args));
  ASSERT_TRUE(next.wait_for_stderr("link: up", 20s)) << next.err();
  next.signal(SIGINT);
  EXPECT_EQ(next.wait(20s), 0) << next.err();
  for (const auto* suffix : {"", "-wal", "-shm", ".lock"}) std::filesystem::remove(database.string() + suffix);
}
