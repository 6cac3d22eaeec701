// `insoled simulate stream`: a simulated insole sending frames in real time (or X times faster)
// to a file, a serial device or pseudo-terminal, a TCP peer or stdout. The samples and the wire
// bytes come from core::simulated_link; pacing, signals and I/O live here.
#include <chrono>
#include <cmath>
#include <csignal>
#include <iostream>
#include <signal.h>
#include <thread>

#include "core/sim/sim_source.hpp"
#include "server/cli/byte_sink.hpp"
#include "server/cli/simulate_command.hpp"

namespace insoled::server::cli {

namespace {

volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_stop_signal(int) { g_stop = 1; }
bool stop_requested() { return g_stop != 0; }

struct stream_options {
  simulate_common common;
  std::string format = "binary";
  double speed = 1;
  std::string faults = "none";
  std::string to;
  std::string scenario = "day";
  double hours = 0;
};

int run_stream(const stream_options& o) {
  std::string why;
  const auto faults = core::parse_link_fault_spec(o.faults, &why);
  if (!faults) {
    std::cerr << "insoled simulate stream: --faults: " << why << "\n";
    return exit_usage;
  }
  core::sim_source_params p;
  p.group = o.common.sim_group();
  p.seed = o.common.seed;
  p.noisy_insole = o.common.insole == "noisy";
  p.initiation_dip_share = o.common.initiation_dip;
  p.scenario = o.scenario == "trials" ? core::sim_scenario::trials : core::sim_scenario::day;
  p.format = o.format == "text" ? core::wire_format::text : core::wire_format::binary;
  p.faults = *faults;
  p.hours = o.hours;
  core::simulated_insole link(p);

  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;  // no SA_RESTART: a blocked write returns EINTR
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  std::signal(SIGPIPE, SIG_IGN);  // a closed peer shows as EPIPE from write()

  byte_sink sink(o.to);
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  std::string batch;
  std::uint64_t sent = 0;
  while (!link.done() && !stop_requested()) {
    // Everything due by now (at least one sample), then one write.
    batch.clear();
    const double wall_s = std::chrono::duration<double>(clock::now() - start).count();
    do {
      batch += link.next_bytes();
      ++sent;
    } while (!link.done() && (o.speed <= 0 || link.sample_t_s() / o.speed < wall_s) && batch.size() < 65536);
    const auto r = sink.write_all(batch, stop_requested);
    if (r == byte_sink::result::closed) {
      std::cerr << "insoled simulate stream: peer closed after " << sent << " samples\n";
      return exit_ok;
    }
    if (r == byte_sink::result::interrupted) break;
    if (o.speed > 0) {
      const double next_s = (link.sample_t_s() + 1.0 / link.fs_hz()) / o.speed;
      std::this_thread::sleep_until(start +
                                    std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(next_s)));
    }
  }
  std::cerr << "insoled simulate stream: stopped after " << sent << " samples\n";
  return exit_ok;
}

}  // namespace

std::function<int()> add_simulate_stream(CLI::App& simulate) {
  auto o = std::make_shared<stream_options>();
  auto* app =
      simulate.add_subcommand("stream", "Stream frames in real time (or faster) to a file, tty, TCP peer or stdout");
  add_simulate_common_options(*app, o->common);
  app->add_option("--format", o->format, "Wire format (PROTOCOL.md sections 2, 3)")
      ->check(CLI::IsMember({"binary", "text"}))
      ->capture_default_str();
  app->add_option("--speed", o->speed, "Times real time; 0 = as fast as the sink takes it")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  app->add_option("--faults", o->faults,
                  "Link faults: none | bluetooth | harsh | drop=P,garble=P,burst=P[:N],silence=EVERY_S:DUR_S,drift=PPM")
      ->capture_default_str();
  app->add_option("--scenario", o->scenario, "What the wearer does")
      ->check(CLI::IsMember({"day", "trials"}))
      ->capture_default_str();
  app->add_option("--hours", o->hours, "Stop after this much simulated time; 0 = never")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  app->add_option("--to", o->to, "PATH (file, serial device, pty), tcp://HOST:PORT, or - for stdout")->required();
  return [o] { return run_stream(*o); };
}

}  // namespace insoled::server::cli
