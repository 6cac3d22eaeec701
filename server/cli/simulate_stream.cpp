// `insoled simulate stream`: a simulated insole sending frames in real time (or X times faster)
// to a file, a serial device or pseudo-terminal, a TCP peer or stdout. The samples and the wire
// bytes come from core::simulated_link; pacing, signals and I/O live here.
#include <chrono>
#include <cmath>
#include <csignal>
#include <iostream>

#include "core/sim/sim_source.hpp"
#include "server/cli/byte_sink.hpp"
#include "server/cli/simulate_command.hpp"
#include "server/cli/stop_signals.hpp"

namespace insoled::server::cli {

namespace {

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

  // Pacing and a full peer both wait in `stops`, so SIGINT or SIGTERM stop the stream at any moment.
  stop_signals stops;
  std::signal(SIGPIPE, SIG_IGN);  // a closed peer shows as EPIPE from write()

  byte_sink sink(o.to);
  std::cerr << "insoled simulate stream: sending " << o.format << " frames to " << sink.kind();
  if (sink.kind() != "stdout") std::cerr << " " << o.to;
  if (o.speed > 0)
    std::cerr << " at " << o.speed << "x real time\n";
  else
    std::cerr << " as fast as it takes them\n";
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  std::string batch;
  std::uint64_t sent = 0;
  while (!link.done() && !stops.requested()) {
    // Everything due by now (at least one sample), then one write.
    batch.clear();
    const double wall_s = std::chrono::duration<double>(clock::now() - start).count();
    do {
      batch += link.next_bytes();
      ++sent;
    } while (!link.done() && (o.speed <= 0 || link.sample_t_s() / o.speed < wall_s) && batch.size() < 65536);
    const auto r = sink.write_all(batch, stops);
    if (r == byte_sink::result::closed) {
      std::cerr << "insoled simulate stream: peer closed after " << sent << " samples\n";
      return exit_ok;
    }
    if (r == byte_sink::result::interrupted) break;
    if (o.speed > 0) {
      const double next_s = (link.sample_t_s() + 1.0 / link.fs_hz()) / o.speed;
      const auto due = start + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(next_s));
      if (stops.wait(-1, 0, due) == stop_signals::wake::stop) break;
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
