#pragma once
// Everything `insoled run` can be told, with its defaults. The same keys, documented, are in
// config/insoled.example.json; config_loader.hpp fills this from a file and `--set` overrides.

#include <cstdint>
#include <string>

#include "config/auth_limits.hpp"
#include "core/base/log_level.hpp"
#include "core/classify/method.hpp"
#include "core/daily/daily_summary.hpp"
#include "core/daily/episode_rules.hpp"

namespace insoled::config {

enum class source_kind { serial, tcp, replay, simulator };
enum class frame_format { binary, text };  // PROTOCOL.md sections 2 and 3
using core::log_level;

struct source_config {
  source_kind kind = source_kind::simulator;
  std::string path;                // serial: the tty (/dev/rfcomm0); replay: the file
  std::string host = "127.0.0.1";  // tcp
  std::uint16_t port = 7000;       // tcp
  std::uint32_t baud = 115200;     // serial
  frame_format format = frame_format::binary;
  double replay_speed = 1;  // replay: 1 = real time, N = N times faster
  // replay: when the recording began (ISO-8601 with Z or an offset) if its `# start:` header does
  // not say; empty: the moment the replay began. Samples are stored at start + t_s.
  std::string replay_start;
  bool replay_loop = false;        // replay: start again at the end, continuing the timeline
  std::uint64_t seed = 1;          // simulator: the seed of the simulated day
  std::string faults = "none";     // simulator: link faults, as `insoled simulate stream --faults`
  double silence_timeout_s = 2;    // no good frame for this long: the link is down
  double backoff_initial_s = 0.5;  // first reconnect delay, doubled per failure ...
  double backoff_max_s = 30;       // ... up to this
};

struct wearer_config {
  double height_m = 1.70;         // sensor geometry (PROTOCOL.md section 1)
  std::string group = "healthy";  // "healthy" or "patient": which default model
  std::string time_zone = "UTC";  // IANA name, for calendar days
  // In every API path and export row: [A-Za-z0-9_-], 1..64 characters. Empty: a random id made
  // once and kept in the database (db/meta.hpp).
  std::string id;
  std::string name = "wearer";  // the label a clinician reads
};

struct classifier_config {
  core::classifier_method method = core::classifier_method::ann;
  std::string model;  // model file; empty: the default model of the wearer's group
};

struct storage_config {
  std::string database = "insoled.db";  // SQLite file; empty: store nothing
  double checkpoint_interval_s = 3.5;   // the most of an episode in progress a crash may lose
                                        // (plus the writer's 0.2 s batch delay)
  bool raw_samples = false;             // also keep every sample's ADC counts, a row per minute
  double raw_retention_days = 7;        // raw minutes older than this (behind the newest) go
};

// The clinicians' server (server/http/). Every limit bounds what a peer controls (STYLE habit 7).
struct http_config {
  bool enabled = true;
  std::string bind = "127.0.0.1";  // without TLS only loopback, unless allow_plain_remote
  std::uint16_t port = 8080;       // 0: any free port (the log says which)
  std::string web_root = "web";    // the dashboard's files; relative to the working directory
  std::string tls_cert;            // PEM files; both set: HTTPS and WSS (not built yet: refused)
  std::string tls_key;
  bool allow_plain_remote = false;                  // bind a non-loopback address without TLS (warned at start)
  std::uint32_t threads = 1;                        // I/O threads of the server
  std::uint32_t password_threads = 1;               // threads for logins and password changes (Argon2id)
  std::uint32_t password_queue = 8;                 // of those waiting for one; more: 503 with Retry-After
  std::uint32_t max_header_bytes = 8192;            // request line + headers; more: 431
  std::uint32_t max_body_bytes = 65536;             // request body; more: 413
  std::uint32_t max_target_bytes = 2048;            // request target; more: 414
  double read_timeout_s = 10;                       // a request must arrive whole within this
  double idle_timeout_s = 60;                       // a keep-alive connection without a request is closed
  std::uint32_t max_connections = 1024;             // open TCP connections in all
  std::uint32_t max_connections_per_address = 600;  // from one remote address
  std::uint32_t max_stream_clients = 600;           // WebSocket clients in all
  double summaries_cache_s = 1;                     // a daily summaries answer is reused this long (0: never)
  double requests_per_s_per_token = 50;             // sustained API requests per token or session (burst: 4 s of it)
  double stream_rate_hz = 25;                       // samples per second on the live stream (averaged)
  double stream_history_s = 10;                     // samples a new stream client gets first
  std::uint32_t stream_queue_messages = 256;        // per client; samples dropped oldest first beyond
  double stream_slow_close_s = 5;                   // a client whose queue stays full (or whose socket takes
                                                    // nothing) this long is closed ("too slow")
  std::uint32_t stream_send_buffer_bytes = 65536;   // per client's socket (SO_SNDBUF): what the
                                                    // kernel holds for a client that reads nothing
  double stream_idle_timeout_s = 30;                // no pong (or message) from the client for this long
  std::uint32_t stream_max_message_bytes = 4096;    // inbound WebSocket message limit
  auth_limits auth;                                 // http.session_*, http.login_*
};

// The home's uplink to a clinic hub (server/uplink/, docs/hub.md): with url and token set, every
// episode, gap and daily summary stored also goes to the hub, through an outbox in the SQLite
// file, at least once.
struct uplink_config {
  std::string url;                        // "http://host:port" or "https://host:port"; empty: no uplink
  std::string token;                      // the home's device token, made at the hub
  std::string ca_file;                    // https: PEM of the CAs to trust; empty: the system's store
  std::uint32_t max_batch_items = 500;    // rows per POST
  std::uint32_t max_batch_bytes = 60000;  // JSON bytes per POST (the hub's http.max_body_bytes bounds it)
  double retry_initial_s = 1;             // first retry after a failed POST, doubled per failure ...
  double retry_max_s = 60;                // ... up to this
  double status_interval_s = 1;           // the live status, sent this often while the hub answers
  double timeout_s = 10;                  // one POST: connect, send and answer
};

// `insoled hub` (server/hub/): the clinic's server over PostgreSQL. Its HTTP server is http.*.
struct hub_config {
  std::string database_url;              // libpq connection string or URI; required by `insoled hub`
  std::uint32_t pool_size = 8;           // connections to PostgreSQL
  std::uint32_t max_batch_items = 5000;  // rows in one ingest request; more: 413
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
  uplink_config uplink;
  hub_config hub;
  logging_config logging;
};

}  // namespace insoled::config
