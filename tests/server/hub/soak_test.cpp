// The soak (issue 16, RELIABILITY.md): a simulated recording of INSOLED_SOAK_HOURS (default 24; 168
// for the week, by hand) replayed at INSOLED_SOAK_SPEED times real time (default 1000) through a
// real `insoled run` storing in SQLite, with its uplink to a real `insoled hub` on a real
// PostgreSQL and 50 dashboard clients on the live stream from start to end. Then:
//  - the daemon's memory (VmRSS) and open descriptors stay flat after the first fifth of the run;
//  - every client stayed connected and got the stream all along;
//  - every daily summary the home stored equals the one `insoled summarize` computes offline from
//    the same recording (all fields), and so does every episode;
//  - the hub's record of the wearer equals the home's (episodes, gaps, summaries, all fields).
// Europe/Berlin, starting on the evening before the spring change of 2026, so that the days
// include a 23-hour one. The figures are printed (and recorded as test properties).
//
// The live stream's rate is scaled down with the replay's speed (25 Hz / speed, at least 0.1 Hz)
// so that each client gets a dashboard's number of messages per wall-clock second, not 1000 times
// it: at 1000 times real time that is 0.1 Hz of the recording's time, 100 messages a second.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <mutex>
#include <signal.h>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/insole/calibration.hpp"
#include "core/recording/recording_reader.hpp"
#include "core/recording/recording_writer.hpp"
#include "db/episode_store.hpp"
#include "db/postgres/pg_connection.hpp"
#include "server/records/record_json.hpp"
#include "tests/server/daemon/running_daemon.hpp"
#include "tests/server/http/stream_clients.hpp"
#include "tests/server/hub/hub_process.hpp"
#include "tests/server/hub/record_compare.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/loopback_port.hpp"
#include "tests/support/proc_status.hpp"
#include "tests/support/process.hpp"
#include "tests/support/shared_postgres.hpp"
#include "tests/support/temp_dir.hpp"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define INSOLED_CLANG_ASAN 1
#endif
#endif

namespace insoled::test {
namespace {

using namespace std::chrono_literals;

constexpr const char* zone = "Europe/Berlin";
constexpr const char* start = "2026-03-28T20:00:00+01:00";  // the clocks go forward at 02:00 on the 29th
constexpr int dashboards = 50;

double env_or(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::atof(v) : fallback;
}

struct process_sample {
  double t_s;  // since the replay began
  long rss_kb;
  long fds;
};

long fds_of(pid_t pid) {
  std::error_code ec;
  long n = 0;
  for (std::filesystem::directory_iterator it("/proc/" + std::to_string(pid) + "/fd", ec), end; !ec && it != end;
       it.increment(ec))
    ++n;
  return ec ? -1 : n;
}

// Samples a process's memory and descriptors every 250 ms on a thread of its own until stopped.
class process_watch {
 public:
  explicit process_watch(pid_t pid)
      : thread_([this, pid] {
          const auto t0 = std::chrono::steady_clock::now();
          while (!stop_) {
            const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            samples_.push_back({t, proc_status_kb(pid, "VmRSS"), fds_of(pid)});
            std::unique_lock lock(mutex_);
            wake_.wait_for(lock, 250ms, [this] { return stop_.load(); });
          }
        }) {}
  ~process_watch() { stop(); }
  // The samples taken; joins the thread.
  const std::vector<process_sample>& stop() {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
    return samples_;
  }

 private:
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<process_sample> samples_;  // written by the thread only, read after join
  std::thread thread_;
};

// `in` at the resolution of the wire: each force through the insole's 12-bit counts and back
// (core::calibration, PROTOCOL.md section 2), written to `out`. A replay sends the recording as
// frames of counts, so this is what the daemon classifies; `insoled summarize` of the original,
// full-precision file would see forces the daemon never saw. The recording's header, for its
// wearer's height (`insoled summarize` takes it from there, the daemon from its configuration).
core::recording_header quantize_to_wire(const std::string& in, const std::string& out) {
  std::ifstream is(in);
  std::ofstream os(out);
  core::recording_reader reader(is, in);
  EXPECT_TRUE(reader.read_header()) << in;
  core::recording_writer writer(os);
  writer.write_header(reader.header());
  const core::calibration cal;
  core::recorded_sample s;
  while (reader.next(s)) {
    for (std::size_t i = 0; i < core::sensor_count; ++i) s.force_n[i] = cal.to_newtons(i, cal.to_adc(i, s.force_n[i]));
    writer.write(s);
  }
  EXPECT_FALSE(reader.error()) << in;
  writer.flush();
  return reader.header();
}

TEST(soak, a_replay_at_full_speed_with_50_dashboards_and_the_uplink_keeps_memory_flat_and_every_record_equal) {
  const double hours = env_or("INSOLED_SOAK_HOURS", 24);
  const double speed = env_or("INSOLED_SOAK_SPEED", 1000);
  const double replay_s = hours * 3600 / speed;
  const double stream_rate_hz = std::max(0.1, 25 / speed);
  temp_dir dir;

  const auto simulated = dir.file("simulated.csv"), rec = dir.file("soak.csv");
  const auto sim =
      run_insoled({"simulate", "day", "--hours", std::to_string(hours), "--seed", "31", "--out", simulated}, {},
                  std::chrono::seconds(static_cast<long>(600 + hours * 5)));
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const auto header = quantize_to_wire(simulated, rec);
  ASSERT_TRUE(header.height_m);
  std::filesystem::remove(simulated);

  shared_postgres();
  const auto db_url = fresh_database();
  const std::string wearer = "soak-home";
  const auto device_token = add_hub_wearer(db_url, wearer, "Soak", zone);
  ASSERT_FALSE(device_token.empty());
  const auto hub_port = free_loopback_port();
  auto hub = start_hub(db_url, hub_port);

  const auto home_db = dir.file("home.db");
  const auto token = make_admin_token(home_db);
  child_process daemon(insoled_argv({"run",
                                     "--set",
                                     "http.port=0",
                                     "--set",
                                     "storage.database=" + home_db,
                                     "--set",
                                     "source.kind=replay",
                                     "--set",
                                     "source.path=" + rec,
                                     "--set",
                                     "source.replay_speed=" + std::to_string(speed),
                                     "--set",
                                     std::string("source.replay_start=") + start,
                                     "--set",
                                     "wearer.id=" + wearer,
                                     "--set",
                                     std::string("wearer.time_zone=") + zone,
                                     "--set",
                                     "wearer.height_m=" + std::to_string(*header.height_m),
                                     "--set",
                                     "http.stream_rate_hz=" + std::to_string(stream_rate_hz),
                                     "--set",
                                     "http.requests_per_s_per_token=1000",  // 50 dashboards on one token
                                     "--set",
                                     "uplink.url=http://127.0.0.1:" + std::to_string(hub_port),
                                     "--set",
                                     "uplink.token=" + device_token}));
  const auto port = dashboard_port(daemon);
  ASSERT_NE(port, 0);
  process_watch watch(daemon.pid());
  stream_clients clients(port, token, wearer, dashboards);

  const auto began = std::chrono::steady_clock::now();
  ASSERT_TRUE(daemon.wait_for_stderr("link: finished", std::chrono::seconds(static_cast<long>(120 + 3 * replay_s))))
      << daemon.err();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  const auto got = clients.counts();
  clients.stop();
  const auto samples = watch.stop();
  daemon.signal(SIGINT);  // the outbox goes to the hub before the daemon ends
  ASSERT_EQ(daemon.wait(120s), 0) << daemon.err();

  // Memory and descriptors: flat after the first fifth (SQLite's caches and the stream's queues
  // fill up early; nothing may grow with the record's length).
  ASSERT_GT(samples.size(), 8u);
  const auto& settled = samples[samples.size() / 5];
  long rss_max = 0, fds_max = 0;
  for (std::size_t i = samples.size() / 5; i < samples.size(); ++i) {
    rss_max = std::max(rss_max, samples[i].rss_kb);
    fds_max = std::max(fds_max, samples[i].fds);
  }
  const auto& last = samples.back();
  const auto mb = [](long kb) { return static_cast<double>(kb) / 1024; };
  std::printf(
      "soak: %.0f h at %.0fx in %.0f s wall; daemon VmRSS %.1f MB at the start, %.1f MB at %.0f s, max after "
      "%.1f MB, %.1f MB at the end; descriptors %ld, %ld, max after %ld, %ld\n",
      hours, speed, wall_s, mb(samples.front().rss_kb), mb(settled.rss_kb), settled.t_s, mb(rss_max), mb(last.rss_kb),
      samples.front().fds, settled.fds, fds_max, last.fds);
#if defined(__SANITIZE_ADDRESS__) || defined(INSOLED_CLANG_ASAN)
  // Under ASan its quarantine keeps up to 256 MB of freed memory in the daemon's resident set
  // (measured: 188 to 446 MB over 2 h): the leak checker at the daemon's exit is the check there.
  (void)rss_max;
#else
  EXPECT_LE(rss_max - settled.rss_kb, 8 * 1024) << "memory grew after the first fifth of the run";
#endif
  EXPECT_LE(fds_max - settled.fds, 2) << "descriptors grew after the first fifth of the run";
  RecordProperty("rss_settled_kb", static_cast<int>(settled.rss_kb));
  RecordProperty("rss_max_kb", static_cast<int>(rss_max));

  // The dashboards: connected once and to the end, the stream all along.
  ASSERT_EQ(got.size(), static_cast<std::size_t>(dashboards));
  std::uint64_t min_samples = ~0ull, max_samples = 0, min_status = ~0ull, min_ep = ~0ull, max_ep = 0, drops = 0;
  for (const auto& c : got) {
    EXPECT_EQ(c.connects, 1u);
    drops += c.drops;
    min_samples = std::min(min_samples, c.samples);
    max_samples = std::max(max_samples, c.samples);
    min_status = std::min(min_status, c.statuses);
    min_ep = std::min(min_ep, c.episodes);
    max_ep = std::max(max_ep, c.episodes);
  }
  std::printf(
      "soak: %d dashboards: samples %llu-%llu each (the recording's %.0f at %.2g Hz), status messages at "
      "least %llu, episode messages %llu-%llu, connections lost %llu\n",
      dashboards, static_cast<unsigned long long>(min_samples), static_cast<unsigned long long>(max_samples),
      hours * 3600 * stream_rate_hz, stream_rate_hz, static_cast<unsigned long long>(min_status),
      static_cast<unsigned long long>(min_ep), static_cast<unsigned long long>(max_ep),
      static_cast<unsigned long long>(drops));
  EXPECT_EQ(drops, 0u);
  // Samples may be dropped for a client that falls behind (its queue is bounded); most arrive.
  EXPECT_GE(static_cast<double>(min_samples), 0.8 * hours * 3600 * stream_rate_hz);
  EXPECT_GE(static_cast<double>(min_status), 0.5 * wall_s);  // once a second

  // The home's record against the same recording summarized offline.
  const auto offline = run_insoled({"summarize", rec, "--tz", zone, "--start", start, "--json"}, {},
                                   std::chrono::seconds(static_cast<long>(600 + hours * 5)));
  ASSERT_EQ(offline.exit_code, 0) << offline.err;
  const auto want = nlohmann::json::parse(offline.out);
  db::store_options ro;
  ro.read_only = true;
  db::episode_store home(home_db, ro);
  const auto days = home.summaries_between({1970, 1, 1}, {2200, 1, 1});
  ASSERT_EQ(days.size(), want.at("days").size());
  for (std::size_t i = 0; i < days.size(); ++i)
    EXPECT_TRUE(same_summary(days[i], server::records::summary_from_json(want["days"][i])))
        << days[i].date << ": home " << std::setprecision(17) << days[i].walking_s << " s walking, "
        << days[i].standing_s << " standing, " << days[i].coverage_s << " coverage, " << days[i].steps
        << " steps; offline " << want["days"][i].dump();
  const auto episodes = home.episodes_between(0, 1e12);
  // Episode messages are never dropped: each client has the start and the end of every episode
  // after it joined (the joins take a fraction of a second, tens of seconds of the recording).
  EXPECT_GE(static_cast<double>(min_ep), 2.0 * static_cast<double>(episodes.size()) - 40);
  ASSERT_EQ(episodes.size(), want.at("episodes").size());
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    const auto e = server::records::episode_from_json(want["episodes"][i]);
    EXPECT_TRUE(e.st == episodes[i].st && e.start_t_s == episodes[i].start_t_s && e.end_t_s == episodes[i].end_t_s &&
                e.steps == episodes[i].steps)
        << "episode " << i << ": home " << static_cast<int>(episodes[i].st) << " " << std::setprecision(17)
        << episodes[i].start_t_s << "-" << episodes[i].end_t_s << " steps " << episodes[i].steps << ", offline "
        << static_cast<int>(e.st) << " " << e.start_t_s << "-" << e.end_t_s << " steps " << e.steps;
  }
  EXPECT_EQ(home.db().pragma("integrity_check"), "ok");

  // The hub's copy against the home's.
  db::pg::connection c(db_url);
  const auto rows = expect_same_record(c, wearer, home_db);
  std::printf("soak: %zu days and %zu episodes equal to the offline summary; %zu rows equal at the hub\n", days.size(),
              episodes.size(), rows);
  EXPECT_GE(days.size(), static_cast<std::size_t>(hours / 24));
  hub->signal(SIGTERM);
  EXPECT_EQ(hub->wait(20s), 0) << hub->err();
}

}  // namespace
}  // namespace insoled::test
