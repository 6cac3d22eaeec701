#include "server/link/source_factory.hpp"

#include <fstream>

#include "core/daily/wall_time.hpp"
#include "core/recording/recording_reader.hpp"
#include "server/link/capture_feed.hpp"
#include "server/link/paced_source.hpp"
#include "server/link/recording_feed.hpp"
#include "server/link/serial_source.hpp"
#include "server/link/simulator_feed.hpp"
#include "server/link/tcp_source.hpp"

namespace insoled::server {

namespace {

constexpr double nominal_rate_hz = 100;  // PROTOCOL.md section 1

bool is_recording(const std::string& path) { return path.size() >= 4 && path.compare(path.size() - 4, 4, ".csv") == 0; }

}  // namespace

std::unique_ptr<byte_source> make_byte_source(boost::asio::any_io_executor executor, const config::daemon_config& c) {
  const auto& s = c.source;
  switch (s.kind) {
    case config::source_kind::serial: return std::make_unique<serial_source>(executor, s.path, s.baud);
    case config::source_kind::tcp: return std::make_unique<tcp_source>(executor, s.host, s.port);
    case config::source_kind::replay: {
      std::optional<double> start_t_s;  // checked by the configuration's loader
      if (const auto w = core::parse_wall_time(s.replay_start)) start_t_s = core::to_utc_s(*w, core::time_zone::utc());
      std::unique_ptr<chunk_feed> feed;
      if (is_recording(s.path))
        feed = std::make_unique<recording_feed>(s.path, s.format, core::calibration{}, start_t_s, s.replay_loop);
      else
        feed = std::make_unique<capture_feed>(s.path, s.format, start_t_s);
      return std::make_unique<paced_source>(executor, std::move(feed), 1.0 / (nominal_rate_hz * s.replay_speed));
    }
    case config::source_kind::simulator:
      return std::make_unique<paced_source>(executor, make_simulator_feed(c), 1.0 / nominal_rate_hz);
  }
  return nullptr;
}

config::daemon_config with_replayed_wearer(config::daemon_config c) {
  if (c.source.kind != config::source_kind::replay || !is_recording(c.source.path)) return c;
  std::ifstream in(c.source.path, std::ios::binary);
  core::recording_reader reader(in, c.source.path);
  if (!in || !reader.read_header()) return c;
  const auto& h = reader.header();
  if (h.height_m) c.wearer.height_m = *h.height_m;
  if (!h.group.empty()) c.wearer.group = h.group;
  return c;
}

link_params link_params_of(const config::daemon_config& c) {
  link_params p;
  p.format = c.source.kind == config::source_kind::simulator ? config::frame_format::binary : c.source.format;
  p.silence_timeout_s = c.source.silence_timeout_s;
  p.backoff_initial_s = c.source.backoff_initial_s;
  p.backoff_max_s = c.source.backoff_max_s;
  return p;
}

}  // namespace insoled::server
