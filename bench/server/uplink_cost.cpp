// bench_uplink: what the home's uplink costs the home (issue 15: the sender under 0.1 % of a
// core; BENCHMARKS.md "Clinic hub"). A private PostgreSQL (as the tests start it), a real
// `insoled hub` serving HTTPS with a certificate made here (openssl, P-256), and a real
// `insoled run` on its built-in simulator at real speed, storing into SQLite, its server on, its
// uplink on with the defaults (a status a second, the record as it is stored, one kept-alive
// TLS connection). After a warm-up, over SECONDS: the CPU time of the daemon's "uplink" thread
// (/proc/PID/task/TID/schedstat: nanoseconds on a CPU) and of the whole process; then the same
// daemon with the uplink off (a fresh database), the whole process over the same time. The
// difference of the two processes includes the outbox's triggers in the storage thread.
//
//   bench_uplink [SECONDS] [--plain]   (default 300; --plain: http:// instead of https://)
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <signal.h>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/child_process.hpp"
#include "tests/support/postgres_server.hpp"
#include "tests/support/process.hpp"
#include "tests/support/temp_dir.hpp"

using namespace insoled;
using namespace std::chrono_literals;

namespace {

// Nanoseconds on a CPU of a task (/proc/PID/schedstat or /proc/PID/task/TID/schedstat).
double cpu_ns(const std::string& schedstat) {
  std::ifstream in(schedstat);
  double ns = -1;
  in >> ns;
  return ns;
}

std::string task_named(pid_t pid, const std::string& comm) {
  const auto dir = "/proc/" + std::to_string(pid) + "/task";
  for (const auto& t : std::filesystem::directory_iterator(dir)) {
    std::ifstream in(t.path() / "comm");
    std::string name;
    std::getline(in, name);
    if (name == comm) return (t.path() / "schedstat").string();
  }
  return {};
}

double load_average() {
  std::ifstream in("/proc/loadavg");
  double l = 0;
  in >> l;
  return l;
}

std::string last_line(const std::string& text) {
  auto t = text;
  while (!t.empty() && t.back() == '\n') t.pop_back();
  return t.substr(t.rfind('\n') + 1);
}

struct cost {
  double process_pct = 0, uplink_pct = -1, load = 0;
};

cost measure(const std::vector<std::string>& argv, double seconds, bool uplink) {
  test::child_process daemon(test::insoled_argv(argv));
  if (!daemon.wait_for_stderr(uplink ? "uplink to the hub" : "dashboard at", 30s)) {
    std::fprintf(stderr, "the daemon did not start:\n%s\n", daemon.err().c_str());
    std::exit(1);
  }
  std::this_thread::sleep_for(15s);  // warm-up: the first batch (the whole history) is sent
  const auto proc = "/proc/" + std::to_string(daemon.pid()) + "/schedstat";
  const auto thread = uplink ? task_named(daemon.pid(), "uplink") : std::string();
  if (uplink && thread.empty()) {
    std::fprintf(stderr, "no thread named uplink\n");
    std::exit(1);
  }
  const double p0 = cpu_ns(proc), u0 = uplink ? cpu_ns(thread) : 0, l0 = load_average();
  const auto t0 = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  const double wall_ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
  cost c;
  c.process_pct = 100 * (cpu_ns(proc) - p0) / wall_ns;
  if (uplink) c.uplink_pct = 100 * (cpu_ns(thread) - u0) / wall_ns;
  c.load = (l0 + load_average()) / 2;
  daemon.signal(SIGINT);
  daemon.wait(30s);
  if (uplink && daemon.err().find("0 waiting in the outbox") == std::string::npos)
    std::fprintf(stderr, "warning: the outbox was not empty at the stop:\n%s\n", last_line(daemon.err()).c_str());
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 300;
  bool tls = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--plain")
      tls = false;
    else
      seconds = std::atof(argv[i]);
  }
  test::temp_dir dir;
  test::postgres_server pg;
  pg.create_database("bench");
  const auto db_url = pg.url("bench");
  auto r = test::run_insoled({"hub", "wearer", "add", "home-1", "--name", "Home", "--group", "patient", "--tz", "UTC",
                              "--height", "1.7", "--set", "hub.database_url=" + db_url});
  if (r.exit_code != 0) return std::fprintf(stderr, "%s\n", r.err.c_str()), 1;
  r = test::run_insoled({"hub", "device-token", "home-1", "--set", "hub.database_url=" + db_url});
  const auto token = last_line(r.out);
  const auto cert = dir.file("hub.pem"), key = dir.file("hub.key");
  if (tls) {
    r = test::run_process({"/usr/bin/openssl", "req", "-x509", "-newkey", "ec", "-pkeyopt",
                           "ec_paramgen_curve:prime256v1", "-nodes", "-keyout", key, "-out", cert, "-days", "2",
                           "-subj", "/CN=127.0.0.1", "-addext", "subjectAltName=IP:127.0.0.1"});
    if (r.exit_code != 0) return std::fprintf(stderr, "%s\n", r.err.c_str()), 1;
  }
  std::vector<std::string> hub_argv = {"hub", "--set", "hub.database_url=" + db_url, "--set", "http.port=0"};
  if (tls) hub_argv.insert(hub_argv.end(), {"--set", "http.tls.cert=" + cert, "--set", "http.tls.key=" + key});
  test::child_process hub(test::insoled_argv(hub_argv));
  if (!hub.wait_for_stderr("dashboard and ingest at", 30s)) return std::fprintf(stderr, "%s\n", hub.err().c_str()), 1;
  // "... dashboard and ingest at http[s]://127.0.0.1:PORT/"
  const auto& log = hub.err();
  const auto at = log.find("127.0.0.1:", log.find("dashboard and ingest at")) + 10;
  const auto port = std::stoi(log.substr(at));
  const std::string url = std::string(tls ? "https" : "http") + "://127.0.0.1:" + std::to_string(port);

  std::vector<std::string> on = {"run",
                                 "--set",
                                 "http.port=0",
                                 "--set",
                                 "storage.database=" + dir.file("on.db"),
                                 "--set",
                                 "wearer.id=home-1",
                                 "--set",
                                 "uplink.url=" + url,
                                 "--set",
                                 "uplink.token=" + token};
  if (tls) on.insert(on.end(), {"--set", "uplink.ca_file=" + cert});
  const auto with = measure(on, seconds, true);
  const auto without =
      measure({"run", "--set", "http.port=0", "--set", "storage.database=" + dir.file("off.db")}, seconds, false);
  std::printf("uplink %s, %.0f s each, status every 1 s:\n", tls ? "https" : "http", seconds);
  std::printf("  the uplink thread: %.4f %% of a core\n", with.uplink_pct);
  std::printf("  the daemon, uplink on: %.3f %% of a core (load %.1f)\n", with.process_pct, with.load);
  std::printf("  the daemon, uplink off: %.3f %% of a core (load %.1f)\n", without.process_pct, without.load);
  hub.signal(SIGTERM);
  hub.wait(20s);
  return 0;
}
