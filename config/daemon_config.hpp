#pragma once
// Everything `insoled run` can be told, with its defaults. The same keys, documented, are in
// config/insoled.example.json; config_loader.hpp fills this from a file and `--set` overrides.

#include <cstdint>
#include <string>

#include "core/classify/method.hpp"
#include "core/daily/daily_summary.hpp"
#include "core/daily/episode_rules.hpp"

namespace insoled::config {

enum class source_kind { serial, tcp, replay, simulator };
enum class frame_format { binary, text };  // PROTOCOL.md sections 2 and 3
enum class log_level { debug, info, warning, error };

struct source_config {
  source_kind kind = source_kind::simulator;
  std::string path;                 // serial: the tty (/dev/rfcomm0); replay: the file
  std::string host = "127.0.0.1";   // tcp
  std::uint16_t port = 7000;        // tcp
  std::uint32_t baud = 115200;      // serial
  frame_format format = frame_format::binary;
  double replay_speed = 1;          // replay: 1 = real time, N = N times faster
  // replay: when the recording began (ISO-8601 with Z or an offset) if its `# start:` header does
  // not say; empty: the moment the replay began. Samples are stored at start + t_s.
  std::string replay_start;
  bool replay_loop = false;         // replay: start again at the end, continuing the timeline
  std::uint64_t seed = 1;           // simulator: the seed of the simulated day
  std::string faults = "none";      // simulator: link faults, as `insoled simulate stream --faults`
  double silence_timeout_s = 2;     // no good frame for this long: the link is down
  double backoff_initial_s = 0.5;   // first reconnect delay, doubled per failure ...
  double backoff_max_s = 30;        // ... up to this
};

struct wearer_config {
  double height_m = 1.70;           // sensor geometry (PROTOCOL.md section 1)
  std::string group = "healthy";    // "healthy" or "patient": which default model
  std::string time_zone = "UTC";    // IANA name, for calendar days
};

struct classifier_config {
  core::classifier_method method = core::classifier_method::ann;
  std::string model;                // model file; empty: the default model of the wearer's group
};

struct storage_config {
  std::string database = "insoled.db";  // SQLite file; empty: store nothing
  double checkpoint_interval_s = 3.5;   // the most of an episode in progress a crash may lose
                                        // (plus the writer's 0.2 s batch delay)
  bool raw_samples = false;             // also keep every sample's ADC counts, a row per minute
  double raw_retention_days = 7;        // raw minutes older than this (behind the newest) go
};

struct http_config {
  std::string bind = "127.0.0.1";
  std::uint16_t port = 8080;
};

struct logging_config {
  log_level level = log_level::info;  // to stderr; journald adds its own time stamps
};

struct daemon_config {
  source_config source;
  wearer_config wearer;
  classifier_config classifier;
  storage_config storage;
  // The episode builder's cleaning rules (`episodes.*`; sample_period_s, max_sample_interval_s
  // and min_swing_s are not configurable) and the daily summaries' validity (`summaries.*`).
  // The daemon and `insoled summarize` both take them from here.
  core::episode_rules episodes;
  core::summary_rules summaries;
  http_config http;
  logging_config logging;
};

}  // namespace insoled::config
