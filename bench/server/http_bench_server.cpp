// The clinicians' server alone, for load tests (BENCHMARKS.md): a fresh SQLite file with 30 days
// of summaries, a user and an API token (the real auth_service), the live stream fed by a thread
// publishing synthetic samples at 100 Hz in real time, as the link's strand would.
//
//   bench_http_server [--port N] [--threads N] [--rate-per-token R] [--dir DIR] [--summaries-cache-s S]
//                     [--history-s S]
//
// Prints "port N", "token T" and "pid P" on stdout, then serves until SIGINT/SIGTERM.
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <signal.h>
#include <string>
#include <thread>
#include <unistd.h>

#include "core/daily/time_zone.hpp"
#include "db/episode_store.hpp"
#include "db/reader_pool.hpp"
#include "server/auth/auth_service.hpp"
#include "server/base/host_clock.hpp"
#include "server/http/auth_gate.hpp"
#include "server/http/http_server.hpp"
#include "tests/support/summary_days.hpp"

using namespace insoled;

namespace {

std::atomic<bool> stop_requested{false};
void on_signal(int) { stop_requested = true; }

void store_days(const std::string& path, double now_s) {
  db::episode_store store(path);
  test::store_thirty_summary_days(store.db(), now_s);
}

core::pipeline_sample synthetic(double t_s, long i) {
  core::pipeline_sample s;
  s.sample.t_s = t_s;
  s.sample.st = (i / 1000) % 2 ? core::state::walking : core::state::standing;
  s.sample.confidence = 0.93;
  s.walking_probability = 0.4;
  for (std::size_t k = 0; k < s.force_n.size(); ++k)
    s.force_n[k] = 50 + 40 * std::sin(0.06 * static_cast<double>(i) + static_cast<double>(k));
  s.factors.grf_n = 500 + 100 * std::sin(0.06 * static_cast<double>(i));
  s.factors.grf_l_n = s.factors.grf_n / 2;
  s.factors.grf_r_n = s.factors.grf_n / 2;
  s.factors.cop_x_m = 0.01 * std::sin(0.03 * static_cast<double>(i));
  s.factors.cop_y_m = 0.1 * std::cos(0.03 * static_cast<double>(i));
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  config::http_config cfg;
  cfg.port = 0;
  cfg.threads = 1;
  cfg.requests_per_s_per_token = 1e6;
  cfg.max_connections = 5000;
  cfg.max_connections_per_address = 5000;
  cfg.max_stream_clients = 5000;
  std::string dir = std::filesystem::temp_directory_path() / ("insoled-bench-" + std::to_string(::getpid()));
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--port")
      cfg.port = static_cast<std::uint16_t>(std::stoi(v));
    else if (k == "--threads")
      cfg.threads = static_cast<std::uint32_t>(std::stoi(v));
    else if (k == "--rate-per-token")
      cfg.requests_per_s_per_token = std::stod(v);
    else if (k == "--dir")
      dir = v;
    else if (k == "--summaries-cache-s")
      cfg.summaries_cache_s = std::stod(v);
    else if (k == "--history-s")
      cfg.stream_history_s = std::stod(v);
  }
  std::filesystem::create_directories(dir);
  const std::string db_path = dir + "/bench.db";
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(db_path + suffix);
  const double now_s = server::host_now_s();
  store_days(db_path, now_s);
  server::auth::auth_service auth(db_path, {}, server::auth::password_cost::minimal);
  auth.add_user("bench", server::auth::role::clinician, "bench-password", now_s);
  const auto token = auth.create_token("bench", std::nullopt, now_s);
  server::http::auth_gate gate(auth);
  db::reader_pool readers(db_path, 8);
  server::status_board board(now_s, "synthetic 100 Hz", "ann");
  server::http::wearer_view w{.id = "bench",
                              .name = "Bench Wearer",
                              .group = "healthy",
                              .tz = core::time_zone::utc(),
                              .lag_s = 0.69,
                              .max_lag_s = 2.79,
                              .status = &board,
                              .store = &readers};
  server::http::http_server srv(cfg, {w}, &gate, "bench", 0.01);
  srv.attach({&board});
  srv.start();
  std::printf("port %u\ntoken %s\npid %d\n", srv.port(), token.token.c_str(), ::getpid());
  std::fflush(stdout);
  ::signal(SIGINT, on_signal);
  ::signal(SIGTERM, on_signal);
  // The feeder: 100 Hz in real time, one sample per 10 ms tick.
  long i = 0;
  auto next = std::chrono::steady_clock::now();
  while (!stop_requested) {
    next += std::chrono::milliseconds(10);
    std::this_thread::sleep_until(next);
    board.publish(synthetic(server::host_now_s(), i++));
  }
  srv.stop();
  std::filesystem::remove_all(dir);
  return 0;
}
