// bench_daemon: the daemon's real-time numbers for BENCHMARKS.md.
//
//  1. Latency from the last byte of a frame arriving through a real pseudo-terminal to its
//     classified state being published on the status board (the ANN, post-filter and off-feet
//     rule of a full-size model), frames at 100 Hz; p50, p90, p99, max.
//  2. CPU (utime + stime from /proc/PID/stat) and peak RSS (VmHWM) of a running `insoled run`
//     (storing episodes in a temporary SQLite file), on a pty fed by `insoled simulate stream`,
//     and on the built-in simulator.
//
// Usage: bench_daemon [SECONDS_PER_RUN]   (default 60; the latency run takes a third of it)
//        bench_daemon --latency-only SECONDS [--fifo]   (--fifo: the daemon thread SCHED_FIFO 20)
//        bench_daemon --save-model PATH     (writes the full-size bench model, for manual runs)
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <pthread.h>
#include <pty.h>
#include <random>
#include <sched.h>
#include <signal.h>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/strand.hpp>

#include "config/model_file.hpp"
#include "core/classify/make_classifier.hpp"
#include "core/classify/sample_pipeline.hpp"
#include "core/wire/frame_encoder.hpp"
#include "proc_stats.hpp"  // beside this file
#include "server/base/host_clock.hpp"
#include "server/base/log.hpp"
#include "server/link/live_link.hpp"
#include "server/link/serial_source.hpp"
#include "server/link/status_board.hpp"

using namespace insoled;
using clock_type = std::chrono::steady_clock;

namespace {

// A full-size model with random ANN weights: the same arithmetic as a trained one.
core::model bench_model() {
  core::model m;
  m.group = "healthy";  // a model file names one of the two groups
  m.tam = {8, 8};
  m.off_feet.standing_load_n = 80;
  m.ann_filter = {0.1, 3};
  std::mt19937 rng(1);
  std::normal_distribution<double> n(0, 0.3);
  m.ann.input_scale = {200, 0.2, 0.3, 0.2, 0.2, 0.3, 0.3, 90, 3000, 3000};
  m.ann.w1 = Eigen::MatrixXd(20, 10);
  m.ann.b1 = Eigen::VectorXd(20);
  m.ann.w2 = Eigen::VectorXd(20);
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 10; ++j) m.ann.w1(i, j) = n(rng);
    m.ann.b1(i) = n(rng);
    m.ann.w2(i) = n(rng);
  }
  return m;
}

core::raw_frame frame_of(std::uint64_t k) {
  core::raw_frame f;
  f.flags = core::flag_left_link_up;
  f.seq = static_cast<std::uint16_t>(k);
  f.t_ms = static_cast<std::uint32_t>(k * 10);
  const double phase = static_cast<double>(k % 100) / 100.0;
  for (std::size_t i = 0; i < core::sensor_count; ++i)
    f.adc[i] = static_cast<std::uint16_t>(1500 + 1000 * std::sin(6.283 * phase + static_cast<double>(i)));
  return f;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

void latency_through_pty(int seconds, bool fifo = false) {
  int master = -1, slave = -1;
  if (::openpty(&master, &slave, nullptr, nullptr, nullptr) != 0) throw std::runtime_error("openpty");
  const std::string path = ::ttyname(slave);
  const std::size_t count = static_cast<std::size_t>(seconds) * 100;

  std::vector<clock_type::time_point> published(count + 1);
  std::atomic<std::size_t> n_published{0};
  boost::asio::io_context io;
  auto strand = boost::asio::make_strand(io);
  server::status_board status(server::host_now_s(), "bench", "ann");
  status.add_listener([&](const core::pipeline_sample&) {
    const auto i = n_published.load(std::memory_order_relaxed);
    if (i < published.size()) published[i] = clock_type::now();
    n_published.store(i + 1, std::memory_order_release);
  });
  const auto m = bench_model();
  auto pipeline =
      std::make_unique<core::sample_pipeline>(core::calibration{}, core::make_sensor_geometry(1.7), 100, m.factors,
                                              core::make_classifier(m, core::classifier_method::ann));
  auto link = server::make_live_link(strand, std::make_unique<server::serial_source>(strand, path, 115200),
                                     server::link_params{}, std::move(pipeline), status, nullptr);
  link->start();
  std::thread io_thread([&] {
    if (fifo) {  // as config/insoled.service runs the daemon: SCHED_FIFO, priority 20
      sched_param p{};
      p.sched_priority = 20;
      if (::pthread_setschedparam(::pthread_self(), SCHED_FIFO, &p) != 0)
        std::printf("  (SCHED_FIFO not permitted; default scheduling)\n");
    }
    io.run();
  });
  status.wait_until([](const auto& s) { return s.counters.connects == 1; },
                    clock_type::now() + std::chrono::seconds(10));

  std::vector<clock_type::time_point> last_byte(count), last_written(count);
  const auto start = clock_type::now();
  for (std::size_t k = 0; k < count; ++k) {
    std::this_thread::sleep_until(start + std::chrono::milliseconds(10 * k));
    const auto bytes = core::encode_binary_frame(frame_of(k));
    if (::write(master, bytes.data(), bytes.size() - 1) != static_cast<ssize_t>(bytes.size() - 1)) break;
    last_byte[k] = clock_type::now();
    if (::write(master, bytes.data() + bytes.size() - 1, 1) != 1) break;
    last_written[k] = clock_type::now();
  }
  status.wait_until([&](const auto& s) { return s.samples >= count; }, clock_type::now() + std::chrono::seconds(10));
  link->stop();
  io_thread.join();
  ::close(master);
  ::close(slave);

  // Upper bound: from just before the write(2) of the last byte (the writer may be preempted in
  // between, which counts against the daemon). The write itself is reported beside it.
  std::vector<double> ms, write_ms;
  const std::size_t got = std::min(n_published.load(), count);
  for (std::size_t k = 0; k < got; ++k) {
    ms.push_back(std::chrono::duration<double, std::milli>(published[k] - last_byte[k]).count());
    write_ms.push_back(std::chrono::duration<double, std::milli>(last_written[k] - last_byte[k]).count());
  }
  std::printf("latency, last byte through a pty to the published state (ANN), %zu frames at 100 Hz%s:\n", got,
              fifo ? ", daemon thread SCHED_FIFO 20" : "");
  std::printf("  p50 %.3f ms  p90 %.3f ms  p99 %.3f ms  max %.3f ms\n", percentile(ms, 0.5), percentile(ms, 0.9),
              percentile(ms, 0.99), percentile(ms, 1.0));
  std::printf("  (the write(2) of that byte itself: p50 %.3f ms  p99 %.3f ms  max %.3f ms)\n",
              percentile(write_ms, 0.5), percentile(write_ms, 0.99), percentile(write_ms, 1.0));
  std::fflush(stdout);
}

pid_t spawn(const std::vector<std::string>& argv, int stdout_fd) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (stdout_fd >= 0) ::dup2(stdout_fd, 1);
    const int null_fd = ::open("/dev/null", O_RDWR);
    ::dup2(null_fd, 2);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  return pid;
}

void stop(pid_t pid) {
  ::kill(pid, SIGTERM);
  int status = 0;
  for (int i = 0; i < 200 && ::waitpid(pid, &status, WNOHANG) == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (::waitpid(pid, &status, WNOHANG) == 0) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
  }
}

// `insoled run` with its defaults (the ANN of models/healthy.json) but a temporary database.
void resources_of_insoled_run(const std::string& insoled, bool on_pty, int seconds) {
  int master = -1, slave = -1;
  const auto database = (std::filesystem::temp_directory_path() / "insoled_bench.db").string();
  std::vector<std::string> argv{insoled, "run", "--set", "storage.database=" + database};
  if (on_pty) {
    if (::openpty(&master, &slave, nullptr, nullptr, nullptr) != 0) throw std::runtime_error("openpty");
    argv.insert(argv.end(), {"--set", "source.kind=serial", "--set", std::string("source.path=") + ::ttyname(slave)});
  }
  const pid_t daemon = spawn(argv, -1);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // opened and in raw mode
  const pid_t insole = on_pty ? spawn({insoled, "simulate", "stream", "--to", "-"}, master) : -1;
  std::this_thread::sleep_for(std::chrono::seconds(2));  // warmed up
  const double cpu0 = bench::cpu_s(daemon);
  const auto t0 = clock_type::now();
  std::this_thread::sleep_for(std::chrono::seconds(seconds));
  const double cpu1 = bench::cpu_s(daemon);
  const double peak_rss_mib = static_cast<double>(bench::status_kib(daemon, "VmHWM")) / 1024;
  const double wall = std::chrono::duration<double>(clock_type::now() - t0).count();
  std::printf("insoled run, %s, %d s at 100 Hz: CPU %.3f %% of one core, peak RSS %.1f MiB\n",
              on_pty ? "serial pty fed by 'insoled simulate stream'" : "built-in simulator (default)", seconds,
              100 * (cpu1 - cpu0) / wall, peak_rss_mib);
  if (insole > 0) stop(insole);
  stop(daemon);
  if (on_pty) {
    ::close(master);
    ::close(slave);
  }
  for (const auto* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(database + suffix);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 2 && std::string(argv[1]) == "--save-model") {  // a model file for manual runs
    config::save_model(bench_model(), argv[2]);
    return 0;
  }
  if (argc > 2 && std::string(argv[1]) == "--latency-only") {
    server::set_log_level(server::log_level::warning);
    latency_through_pty(std::atoi(argv[2]), argc > 3 && std::string(argv[3]) == "--fifo");
    return 0;
  }
  const int seconds = argc > 1 ? std::atoi(argv[1]) : 60;
  server::set_log_level(server::log_level::warning);
  latency_through_pty(std::max(5, seconds / 3));
  resources_of_insoled_run(INSOLED_BINARY, true, seconds);
  resources_of_insoled_run(INSOLED_BINARY, false, seconds);
  return 0;
}
