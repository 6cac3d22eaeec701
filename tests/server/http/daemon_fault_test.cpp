// `insoled run` as a process replaying a simulated walk read by an insole with a dead left heel
// sensor: the fault is one log line, it shows in the status API (read over real HTTP with a real
// login), the episodes recorded while it is active carry data_quality "sensor_fault" (JSON and
// CSV), and a restart keeps the fault (the learnt state). The same walk on a sound insole raises
// nothing. A 5th-metatarsal channel exchanged between the insoles is logged, shown and marked on
// both sensors as swapped.
#include <regex>
#include <signal.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/recording/recording_writer.hpp"
#include "core/sim/sim_sensor_fault.hpp"
#include "core/sim/sim_trial.hpp"
#include "tests/server/daemon/running_daemon.hpp"
#include "tests/server/http/http_test_support.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/resting_recording.hpp"

using namespace insoled;
using namespace std::chrono_literals;
using nlohmann::json;

namespace {

constexpr const char* replay_start = "2026-01-05T10:00:00Z";
constexpr double replay_start_t_s = 1767607200;  // the same instant

// A simulated walk of 60 m with turns every 15 m, with `fault` (e.g. the left heel, sensor 4,
// reading nothing) from the first sample, of a wearer of 1.70 m (a replay takes its wearer from
// the header: the resting recording's, for the restart).
void write_walk(const std::string& path, const core::sensor_fault_injection& f) {
  const auto cohort = core::make_cohort(core::sim_group::healthy, 1, 9);
  core::trial_params p;
  p.distance_m = 60;
  p.turn_every_m = 15;
  auto rec = core::simulate_trial(cohort.front(), 1, 9, core::clean_insole(), p);
  core::sensor_fault_injector inject(f, 1);
  for (auto& s : rec.samples) inject.apply(s.t_s, s.force_n);
  rec.header.has_state_column = false;
  rec.header.height_m = 1.70;
  core::write_recording(path, rec);
}

core::sensor_fault_injection injected(core::injected_fault kind, std::size_t sensor) {
  core::sensor_fault_injection f;
  f.kind = kind;
  f.sensor = sensor;
  return f;
}

struct replay {
  explicit replay(const std::string& rec, const std::string& db)
      : daemon(test::insoled_argv({"run", "--set", "http.port=0", "--set", "source.kind=replay", "--set",
                                   "source.path=" + rec, "--set", "source.replay_speed=100", "--set",
                                   std::string("source.replay_start=") + replay_start, "--set",
                                   "storage.database=" + db})) {}
  ~replay() {
    daemon.signal(SIGINT);
    EXPECT_EQ(daemon.wait(20s), 0) << daemon.err();
  }

  // The port of the logged dashboard URL; 0 when it did not show.
  std::uint16_t port() { return test::dashboard_port(daemon); }
  // Logs in as admin with the password of the first start; the session cookie, "" on failure.
  std::string log_in(std::uint16_t port) {
    if (!daemon.wait_for_stderr("log in as admin", 30s)) return {};
    std::smatch m;
    const std::string err = daemon.err();
    if (!std::regex_search(err, m, std::regex("log in as admin with password ([^ \n]+)"))) return {};
    const auto login =
        test::fetch(port, boost::beast::http::verb::post, "/api/v1/session",
                    {{"Origin", "http://127.0.0.1:" + std::to_string(port)}, {"Content-Type", "application/json"}},
                    json{{"user", "admin"}, {"password", m[1].str()}}.dump());
    if (login.status != 200) return {};
    const auto c = login.header("set-cookie");
    return c.substr(0, c.find(';'));
  }

  test::child_process daemon;
};

struct wearer_api {
  std::uint16_t port;
  std::string cookie, id;

  json get(const std::string& path) const {
    const auto r =
        test::fetch(port, boost::beast::http::verb::get, "/api/v1/wearers/" + id + path, {{"Cookie", cookie}});
    EXPECT_EQ(r.status, 200u) << path << ": " << r.body;
    return r.status == 200 ? json::parse(r.body) : json();
  }
  std::string get_text(const std::string& path) const {
    return test::fetch(port, boost::beast::http::verb::get, "/api/v1/wearers/" + id + path, {{"Cookie", cookie}}).body;
  }
};

wearer_api connect(replay& r) {
  wearer_api api{r.port(), {}, {}};
  if (api.port == 0) return api;
  api.cookie = r.log_in(api.port);
  const auto w = test::fetch(api.port, boost::beast::http::verb::get, "/api/v1/wearers", {{"Cookie", api.cookie}});
  if (w.status == 200) api.id = json::parse(w.body)["wearers"][0]["id"];
  return api;
}

}  // namespace

TEST(daemon_faults, a_dead_heel_is_logged_shown_in_the_status_marked_on_episodes_and_kept_across_a_restart) {
  test::temp_dir dir;
  const auto db = dir.file("insoled.db");
  const auto rec = dir.file("walk.csv");
  write_walk(rec, injected(core::injected_fault::dead, 4));
  std::string cookie;
  {
    replay r(rec, db);
    auto api = connect(r);
    ASSERT_FALSE(api.id.empty()) << r.daemon.err();
    cookie = api.cookie;
    ASSERT_TRUE(r.daemon.wait_for_stderr("sensor fault: l_heel dead since 2026-01-05T10:00:", 60s)) << r.daemon.err();
    ASSERT_TRUE(r.daemon.wait_for_stderr("link: finished", 60s)) << r.daemon.err();
    const std::string err = r.daemon.err();
    EXPECT_EQ(std::regex_search(err, std::regex("sensor fault: (?!l_heel)")), false) << "only the dead sensor: " << err;

    const auto status = api.get("/status");
    ASSERT_EQ(status["sensor_faults"].size(), 1u) << status.dump();
    const auto& f = status["sensor_faults"][0];
    EXPECT_EQ(f["sensor"], "l_heel");
    EXPECT_EQ(f["fault"], "dead");
    const double since = f["since_t_s"];
    EXPECT_GT(since, replay_start_t_s);
    EXPECT_LT(since, replay_start_t_s + 30) << "within 30 s of walking";
    EXPECT_EQ(f["since"].get<std::string>().substr(0, 17), "2026-01-05T10:00:");

    // Episodes: those with samples after the fault carry it (the walk in which it was found
    // included), those that ended before it do not.
    const auto page = api.get("/episodes?from=2026-01-05&to=2026-01-06&limit=1000");
    std::size_t marked = 0, clean = 0;
    for (const auto& e : page["episodes"]) {
      const double end = e["end_t_s"];
      if (end > since) {
        EXPECT_EQ(e["data_quality"], "sensor_fault") << e.dump();
        EXPECT_EQ(e["faulty_sensors"], json::array({"l_heel"})) << e.dump();
        ++marked;
      } else if (end <= since) {
        EXPECT_EQ(e["data_quality"], "ok") << e.dump();
        EXPECT_EQ(e["faulty_sensors"], json::array()) << e.dump();
        ++clean;
      }
    }
    EXPECT_GT(marked, 0u) << page.dump();
    EXPECT_GT(clean, 0u) << "the standing before the first strides: " << page.dump();
    const auto csv = api.get_text("/episodes?from=2026-01-05&to=2026-01-06&format=csv");
    EXPECT_NE(csv.find(",in_progress,data_quality,faulty_sensors\r\n"), std::string::npos) << csv;
    EXPECT_NE(csv.find(",sensor_fault,l_heel\r\n"), std::string::npos) << csv;
  }

  // Restarted on the same wearer and insole with nothing to judge: the fault is restored, logged
  // and in the status before any stride.
  test::write_resting_recording(rec);
  {
    replay r(rec, db);
    wearer_api api{r.port(), cookie, {}};
    ASSERT_NE(api.port, 0) << r.daemon.err();
    ASSERT_TRUE(r.daemon.wait_for_stderr("link: finished", 60s)) << r.daemon.err();
    EXPECT_NE(r.daemon.err().find("s on the feet, swing zeros, sensor fault: l_heel dead since 2026-01-05T10:00:"),
              std::string::npos)
        << r.daemon.err();
    const auto w = test::fetch(api.port, boost::beast::http::verb::get, "/api/v1/wearers", {{"Cookie", cookie}});
    ASSERT_EQ(w.status, 200u) << w.body;
    api.id = json::parse(w.body)["wearers"][0]["id"];
    const auto status = api.get("/status");
    ASSERT_EQ(status["sensor_faults"].size(), 1u) << status.dump();
    EXPECT_EQ(status["sensor_faults"][0]["sensor"], "l_heel");
    EXPECT_EQ(status["sensor_faults"][0]["fault"], "dead");
  }
}

TEST(daemon_faults, a_sound_insole_raises_nothing) {
  test::temp_dir dir;
  const auto db = dir.file("insoled.db");
  const auto rec = dir.file("walk.csv");
  write_walk(rec, {});
  replay r(rec, db);
  auto api = connect(r);
  ASSERT_FALSE(api.id.empty()) << r.daemon.err();
  ASSERT_TRUE(r.daemon.wait_for_stderr("link: finished", 60s)) << r.daemon.err();
  EXPECT_EQ(r.daemon.err().find("sensor fault"), std::string::npos) << r.daemon.err();
  const auto status = api.get("/status");
  EXPECT_EQ(status["sensor_faults"], json::array()) << status.dump();
  EXPECT_GT(status["samples"].get<long>(), 3000) << "the whole walk was classified";
  const auto page = api.get("/episodes?from=2026-01-05&to=2026-01-06&limit=1000");
  EXPECT_GE(page["episodes"].size(), 2u) << page.dump();
  for (const auto& e : page["episodes"]) EXPECT_EQ(e["data_quality"], "ok") << e.dump();
}

TEST(daemon_faults, a_channel_swapped_between_the_insoles_is_logged_shown_and_marked_on_both_sensors) {
  test::temp_dir dir;
  const auto db = dir.file("insoled.db");
  const auto rec = dir.file("walk.csv");
  write_walk(rec, injected(core::injected_fault::swapped, 2));  // l_met5 <-> r_met5
  replay r(rec, db);
  auto api = connect(r);
  ASSERT_FALSE(api.id.empty()) << r.daemon.err();
  ASSERT_TRUE(r.daemon.wait_for_stderr("sensor fault: r_met5 swapped since 2026-01-05T10:00:", 60s)) << r.daemon.err();
  ASSERT_TRUE(r.daemon.wait_for_stderr("link: finished", 60s)) << r.daemon.err();
  const std::string err = r.daemon.err();
  EXPECT_NE(err.find("sensor fault: l_met5 swapped since 2026-01-05T10:00:"), std::string::npos) << err;
  EXPECT_EQ(std::regex_search(err, std::regex("sensor fault: (?!l_met5|r_met5)")), false) << "only the pair: " << err;
  const auto status = api.get("/status");
  ASSERT_EQ(status["sensor_faults"].size(), 2u) << status.dump();
  EXPECT_EQ(status["sensor_faults"][0]["sensor"], "l_met5");
  EXPECT_EQ(status["sensor_faults"][1]["sensor"], "r_met5");
  for (const auto& f : status["sensor_faults"]) {
    EXPECT_EQ(f["fault"], "swapped") << f.dump();
    EXPECT_LT(f["since_t_s"].get<double>(), replay_start_t_s + 30) << "within 30 s of walking";
  }
  const auto page = api.get("/episodes?from=2026-01-05&to=2026-01-06&limit=1000");
  std::size_t marked = 0;
  for (const auto& e : page["episodes"])
    if (e["data_quality"] == "sensor_fault") {
      EXPECT_EQ(e["faulty_sensors"], json::array({"l_met5", "r_met5"})) << e.dump();
      ++marked;
    }
  EXPECT_GT(marked, 0u) << page.dump();
}
