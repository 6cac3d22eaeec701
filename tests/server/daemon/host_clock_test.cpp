// Time under a running `insoled run`: the host's wall clock stepped forward and back by hours
// (libfaketime under the daemon, the steady clock left alone as a real clock step leaves it), and
// the wearer's zone changing its offset (daylight saving) or its date (midnight) inside a run. No
// episode runs backwards or overlaps another, no day is stored twice or goes missing, and a step
// of the clock is logged once with its size and shown in the status.
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <signal.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/daily/civil_date.hpp"
#include "core/recording/recording_writer.hpp"
#include "db/episode_store.hpp"
#include "db/time_zone_file.hpp"
#include "tests/server/http/http_test_support.hpp"
#include "tests/server/link/frame_script.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/eventually.hpp"
#include "tests/support/process.hpp"
#include "tests/support/temp_dir.hpp"

using namespace insoled;
using namespace std::chrono_literals;
using nlohmann::json;

namespace {

constexpr const char* libfaketime = "/usr/lib/x86_64-linux-gnu/faketime/libfaketime.so.1";

double wall_now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::uint16_t port_of(test::child_process& daemon) {
  EXPECT_TRUE(daemon.wait_for_stderr("dashboard at http://127.0.0.1:", 60s)) << daemon.err();
  std::smatch m;
  static const std::regex re("dashboard at http://127\\.0\\.0\\.1:([0-9]+)/");
  const std::string err = daemon.err();
  return std::regex_search(err, m, re) ? static_cast<std::uint16_t>(std::stoi(m[1])) : 0;
}

std::string make_token(const std::string& db_path) {
  const auto add = test::run_insoled({"user", "add", "ops", "--role", "admin", "--set", "storage.database=" + db_path},
                                     "clock-test-password-1\n", 60s);
  EXPECT_EQ(add.exit_code, 0) << add.err;
  const auto token =
      test::run_insoled({"token", "create", "--user", "ops", "--set", "storage.database=" + db_path}, {}, 60s);
  EXPECT_EQ(token.exit_code, 0) << token.err;
  return test::last_line(token.out);
}

// Every episode forward in time, none overlapping the one before.
void expect_ordered(const std::vector<core::episode>& eps) {
  for (std::size_t i = 0; i < eps.size(); ++i) {
    EXPECT_GE(eps[i].end_t_s, eps[i].start_t_s) << "episode " << i << " runs backwards";
    if (i > 0) {
      EXPECT_GE(eps[i].start_t_s, eps[i - 1].end_t_s - 1e-3) << "episode " << i << " overlaps";
    }
  }
}

// libfaketime re-reads the file at every clock reading: it is replaced whole, never seen half-written.
void step_clock(const test::temp_dir& dir, const std::string& offset) {
  std::filesystem::rename(dir.write("faketime.next", offset + "\n"), dir.file("faketime"));
}

}  // namespace

TEST(host_clock, a_wall_clock_stepped_by_hours_moves_nothing_in_the_record_and_is_logged_once_per_step) {
  if (std::system((std::string("test -r ") + libfaketime).c_str()) != 0) GTEST_SKIP() << "no " << libfaketime;
  test::temp_dir dir;
  const auto db_path = dir.file("home.sqlite");
  const auto token = make_token(db_path);
  const auto clock_file = dir.write("faketime", "+0\n");
  const double started_s = wall_now_s();
  test::child_process daemon({"/usr/bin/env", std::string("LD_PRELOAD=") + libfaketime,
                              "FAKETIME_TIMESTAMP_FILE=" + clock_file, "FAKETIME_NO_CACHE=1", "DONT_FAKE_MONOTONIC=1",
                              test::insoled_argv({})[0], "run", "--set", "http.port=0", "--set", "source.kind=simulator",
                              "--set", "storage.database=" + db_path, "--set", "storage.checkpoint_interval_s=0.2"});
  const auto port = port_of(daemon);
  ASSERT_NE(port, 0);
  const auto wearer = json::parse(test::get(port, "/api/v1/wearers", token).body).at("wearers").at(0).at("id");
  const auto status_path = "/api/v1/wearers/" + wearer.get<std::string>() + "/status";
  const auto status = [&] { return json::parse(test::get(port, status_path, token).body); };
  const auto samples_past = [&](std::uint64_t n) {
    return test::eventually([&] { return status().value("samples", std::uint64_t{0}) >= n; }, 60s, 50ms);
  };
  ASSERT_TRUE(samples_past(200));

  step_clock(dir, "+3h");
  ASSERT_TRUE(daemon.wait_for_stderr("stepped forward by", 30s)) << daemon.err();
  EXPECT_NEAR(status().value("host_clock_offset_s", 0.0), 10800, 30);
  const auto after_forward = status().value("samples", std::uint64_t{0});
  ASSERT_TRUE(samples_past(after_forward + 200)) << status().dump() << daemon.err();

  step_clock(dir, "-2h");
  ASSERT_TRUE(daemon.wait_for_stderr("stepped back by", 30s)) << daemon.err();
  EXPECT_NEAR(status().value("host_clock_offset_s", 0.0), -7200, 30);
  const auto after_back = status().value("samples", std::uint64_t{0});
  ASSERT_TRUE(samples_past(after_back + 200)) << status().dump() << daemon.err();
  // The live sample's time is the record's, not the stepped clock's.
  EXPECT_NEAR(status().at("current").value("t_s", 0.0), wall_now_s(), 30);

  daemon.signal(SIGINT);
  ASSERT_EQ(daemon.wait(30s), 0) << daemon.err();
  const double stopped_s = wall_now_s();
  const std::string log = daemon.err();
  EXPECT_EQ(std::regex_search(log, std::regex("stepped forward by 1080[0-9]")), true) << log;
  std::size_t steps = 0;
  for (auto at = log.find("host clock:"); at != std::string::npos; at = log.find("host clock:", at + 1)) ++steps;
  EXPECT_EQ(steps, 2u) << log;

  db::store_options o;
  o.read_only = true;
  db::episode_store store(db_path, o);
  const auto eps = store.episodes_between(0, 1e12);
  ASSERT_FALSE(eps.empty());
  expect_ordered(eps);
  // Every episode inside the run's real time: nothing stamped 3 h ahead or 2 h behind.
  EXPECT_GE(eps.front().start_t_s, started_s - 5);
  EXPECT_LE(eps.back().end_t_s, stopped_s + 5);
  // One summary per local day the run touched, none for the days the stepped clock pointed at.
  const auto utc = core::time_zone::utc();
  const auto days = store.summaries_between(utc.local_date(started_s - 86400), utc.local_date(stopped_s + 86400));
  ASSERT_FALSE(days.empty());
  EXPECT_LE(days.size(), 2u);
  for (const auto& d : days)
    EXPECT_TRUE(d.date == core::to_string(utc.local_date(started_s)) ||
                d.date == core::to_string(utc.local_date(stopped_s)))
        << d.date;
}

// A replay on the recording's own time, through the wearer's zone: "autumn" crosses the change
// back from summer time (a 25-hour day), "spring" the change forward (23 hours), "midnight" the
// local date. Each minute of the recording lands once, in the right local day.
TEST(host_clock, daylight_saving_and_midnight_inside_a_run_give_each_local_day_once_with_its_minutes) {
  struct crossing {
    const char* name;
    const char* start;       // the recording's first sample, UTC
    core::civil_date first;  // its local day in Europe/Berlin
    double first_day_s;      // of the 120 s, those in `first`
  };
  const crossing crossings[] = {
      {"autumn", "2026-10-25T00:59:00Z", {2026, 10, 25}, 120},
      {"spring", "2026-03-29T00:59:00Z", {2026, 3, 29}, 120},
      {"midnight", "2026-10-24T21:59:00Z", {2026, 10, 24}, 60},
  };
  const auto berlin = db::load_time_zone("Europe/Berlin");
  for (const auto& c : crossings) {
    SCOPED_TRACE(c.name);
    test::temp_dir dir;
    const auto rec = dir.file("day.csv");
    core::write_recording(rec, test::scripted_recording(120, c.start));
    const auto db_path = dir.file("home.sqlite");
    test::child_process daemon(test::insoled_argv(
        {"run", "--set", "http.port=0", "--set", "source.kind=replay", "--set", "source.path=" + rec, "--set",
         "source.replay_speed=40", "--set", "storage.database=" + db_path, "--set", "wearer.time_zone=Europe/Berlin",
         "--set", "summaries.valid_min_coverage_h=0"}));
    ASSERT_TRUE(daemon.wait_for_stderr("link: finished", 60s)) << daemon.err();
    daemon.signal(SIGINT);
    ASSERT_EQ(daemon.wait(30s), 0) << daemon.err();

    db::store_options o;
    o.read_only = true;
    db::episode_store store(db_path, o);
    expect_ordered(store.episodes_between(0, 1e12));
    const auto days = store.summaries_between(core::civil_from_days(core::days_from_civil(c.first) - 1), core::next_day(core::next_day(c.first)));
    const bool two_days = c.first_day_s < 120;
    ASSERT_EQ(days.size(), two_days ? 2u : 1u);
    EXPECT_EQ(days[0].date, core::to_string(c.first));
    EXPECT_NEAR(days[0].coverage_s, c.first_day_s, 1.5);
    if (two_days) {
      EXPECT_EQ(days[1].date, core::to_string(core::next_day(c.first)));
      EXPECT_NEAR(days[1].coverage_s, 120 - c.first_day_s, 1.5);
    }
    double total_s = 0;
    for (const auto& d : days) total_s += d.coverage_s;
    EXPECT_NEAR(total_s, 120, 1.5);
    // The day's own length in that zone: 25 h at the autumn change, 23 h in spring.
    const double day_s = berlin.day_start_t_s(core::next_day(c.first)) - berlin.day_start_t_s(c.first);
    EXPECT_EQ(day_s, std::string(c.name) == "autumn" ? 90000 : std::string(c.name) == "spring" ? 82800 : 86400);
  }
}
