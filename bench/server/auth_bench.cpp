// The authentication core on a real SQLite file in /tmp: what each request pays to be
// authenticated (bearer(), session()), and a failed login for a known user with a wrong password
// against one for an unknown user (both check one interactive Argon2id hash, so they should take
// the same time). Results in BENCHMARKS.md.
#include <filesystem>
#include <string>

#include <benchmark/benchmark.h>

#include "server/auth/auth_service.hpp"

namespace {

using insoled::server::auth::auth_service;
using insoled::server::auth::password_cost;
using insoled::server::auth::role;

constexpr double t0 = 1.8e9;

// One service on a fresh file, removed at exit; no lockout gets in the way.
struct bench_service {
  std::filesystem::path path = std::filesystem::temp_directory_path() / "insoled_auth_bench.db";
  std::unique_ptr<auth_service> auth;
  std::string token, session;

  explicit bench_service(password_cost cost) {
    remove_files();
    insoled::config::auth_limits l;
    l.login_max_failures = 1 << 30;
    auth = std::make_unique<auth_service>(path.string(), l, cost);
    auth->add_user("carla", role::clinician, "carla-password", t0);
    token = auth->create_token("carla", std::nullopt, t0).token;
    session = auth->login("carla", "carla-password", "192.0.2.1", t0).session_id;
  }
  ~bench_service() {
    auth.reset();
    remove_files();
  }
  void remove_files() {
    for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(path.string() + s);
  }
};

void bm_bearer(benchmark::State& state) {
  bench_service b(password_cost::minimal);
  for (auto _ : state) benchmark::DoNotOptimize(b.auth->bearer(b.token, t0 + 1));
}
BENCHMARK(bm_bearer);

void bm_session(benchmark::State& state) {
  bench_service b(password_cost::minimal);
  for (auto _ : state) benchmark::DoNotOptimize(b.auth->session(b.session, t0 + 1));
}
BENCHMARK(bm_session);

void bm_login_wrong_password(benchmark::State& state) {
  bench_service b(password_cost::interactive);
  for (auto _ : state) benchmark::DoNotOptimize(b.auth->login("carla", "wrong-password", "192.0.2.2", t0));
}
BENCHMARK(bm_login_wrong_password)->Unit(benchmark::kMillisecond)->Iterations(20);

void bm_login_unknown_user(benchmark::State& state) {
  bench_service b(password_cost::interactive);
  for (auto _ : state) benchmark::DoNotOptimize(b.auth->login("nobody", "wrong-password", "192.0.2.2", t0));
}
BENCHMARK(bm_login_unknown_user)->Unit(benchmark::kMillisecond)->Iterations(20);

}  // namespace
