#include "config/config_loader.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "config/config_error.hpp"
#include "config/config_options.hpp"

using namespace insoled::config;

namespace {

const std::string example = INSOLED_SOURCE_DIR "/config/insoled.example.json";

// A temporary file holding `text`, removed at the end of the scope.
struct temp_file {
  std::filesystem::path path;
  explicit temp_file(const std::string& text) {
    path = std::filesystem::temp_directory_path() /
           ("insoled_config_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            std::to_string(reinterpret_cast<std::uintptr_t>(this)) + ".json");
    std::ofstream(path) << text;
  }
  ~temp_file() { std::filesystem::remove(path); }
};

std::string error_of(const std::optional<std::string>& path, const std::vector<std::string>& sets) {
  try {
    load_config(path, sets);
  } catch (const config_error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(config_loader, no_file_gives_the_defaults_the_simulator) {
  const auto c = load_config(std::nullopt);
  EXPECT_EQ(c.source.kind, source_kind::simulator);
  EXPECT_EQ(c.source.silence_timeout_s, 2);
  EXPECT_EQ(c.source.backoff_max_s, 30);
}

TEST(config_loader, the_example_file_documents_every_key_with_its_default) {
  const auto c = load_config(example);
  const daemon_config d;
  EXPECT_EQ(c.source.kind, d.source.kind);
  EXPECT_EQ(c.source.path, d.source.path);
  EXPECT_EQ(c.source.host, d.source.host);
  EXPECT_EQ(c.source.port, d.source.port);
  EXPECT_EQ(c.source.baud, d.source.baud);
  EXPECT_EQ(c.source.format, d.source.format);
  EXPECT_EQ(c.source.replay_speed, d.source.replay_speed);
  EXPECT_EQ(c.source.seed, d.source.seed);
  EXPECT_EQ(c.source.faults, d.source.faults);
  EXPECT_EQ(c.source.silence_timeout_s, d.source.silence_timeout_s);
  EXPECT_EQ(c.source.backoff_initial_s, d.source.backoff_initial_s);
  EXPECT_EQ(c.source.backoff_max_s, d.source.backoff_max_s);
  EXPECT_EQ(c.wearer.height_m, d.wearer.height_m);
  EXPECT_EQ(c.wearer.group, d.wearer.group);
  EXPECT_EQ(c.wearer.time_zone, d.wearer.time_zone);
  EXPECT_EQ(c.classifier.method, d.classifier.method);
  EXPECT_EQ(c.classifier.model, d.classifier.model);
  EXPECT_EQ(c.storage.database, d.storage.database);
  EXPECT_EQ(c.storage.checkpoint_interval_s, d.storage.checkpoint_interval_s);
  EXPECT_EQ(c.storage.raw_samples, d.storage.raw_samples);
  EXPECT_EQ(c.storage.raw_retention_days, d.storage.raw_retention_days);
  EXPECT_EQ(c.episodes.min_duration_s, d.episodes.min_duration_s);
  EXPECT_EQ(c.episodes.merge_gap_s, d.episodes.merge_gap_s);
  EXPECT_EQ(c.episodes.settle_s, d.episodes.settle_s);
  EXPECT_EQ(c.episodes.min_walking_steps, d.episodes.min_walking_steps);
  EXPECT_EQ(c.episodes.max_gap_inside_s, d.episodes.max_gap_inside_s);
  EXPECT_EQ(c.summaries.valid_min_coverage_h, d.summaries.valid_min_coverage_h);
  EXPECT_EQ(c.http.bind, d.http.bind);
  EXPECT_EQ(c.http.port, d.http.port);
  EXPECT_EQ(c.http.auth.session_idle_min, d.http.auth.session_idle_min);
  EXPECT_EQ(c.http.auth.session_max_h, d.http.auth.session_max_h);
  EXPECT_EQ(c.http.auth.login_max_failures, d.http.auth.login_max_failures);
  EXPECT_EQ(c.http.auth.login_window_s, d.http.auth.login_window_s);
  EXPECT_EQ(c.http.auth.login_lockout_s, d.http.auth.login_lockout_s);
  EXPECT_EQ(c.http.auth.login_tracked_max, d.http.auth.login_tracked_max);
  EXPECT_EQ(c.logging.level, d.logging.level);

  // And every key of the loader's table appears in it.
  std::ifstream in(example);
  const auto j = nlohmann::json::parse(in, nullptr, true, true);
  for (const auto& o : detail::options()) {
    std::string pointer(o.key);  // "episodes.min_duration_s.walking" -> "/episodes/min_duration_s/walking"
    std::replace(pointer.begin(), pointer.end(), '.', '/');
    EXPECT_TRUE(j.contains(nlohmann::json::json_pointer("/" + pointer))) << o.key;
  }
}

TEST(config_loader, overrides_apply_in_order_after_the_file) {
  temp_file f(R"({"source": {"kind": "tcp", "port": 9000}, "wearer": {"height_m": 1.6}})");
  const auto c = load_config(f.path.string(),
                             {"wearer.height_m=1.8", "source.host=10.0.0.2", "source.port=9001", "source.port=9002"});
  EXPECT_EQ(c.source.kind, source_kind::tcp);
  EXPECT_EQ(c.source.host, "10.0.0.2");
  EXPECT_EQ(c.source.port, 9002);
  EXPECT_DOUBLE_EQ(c.wearer.height_m, 1.8);
}

TEST(config_loader, login_and_session_limits_come_from_http_keys) {
  temp_file f(R"({"http": {"session_idle_min": 10, "login_max_failures": 3}})");
  const auto c = load_config(f.path.string(), {"http.session_max_h=2", "http.login_window_s=60",
                                               "http.login_lockout_s=120", "http.login_tracked_max=500"});
  EXPECT_EQ(c.http.auth.session_idle_min, 10);
  EXPECT_EQ(c.http.auth.session_max_h, 2);
  EXPECT_EQ(c.http.auth.login_max_failures, 3);
  EXPECT_EQ(c.http.auth.login_window_s, 60);
  EXPECT_EQ(c.http.auth.login_lockout_s, 120);
  EXPECT_EQ(c.http.auth.login_tracked_max, 500u);
}

struct bad_case {
  const char* legend;
  const char* file;  // nullptr: no file
  std::vector<std::string> sets;
  const char* message;
};

TEST(config_loader, each_bad_configuration_stops_with_its_exact_line) {
  const std::vector<bad_case> cases = {
      {"height out of range",
       R"({"wearer": {"height_m": 17}})",
       {},
       "config: wearer.height_m must be between 0.5 and 2.5, got 17"},
      {"height from --set",
       nullptr,
       {"wearer.height_m=0.1"},
       "config: wearer.height_m must be between 0.5 and 2.5, got 0.1"},
      {"height of the wrong type",
       R"({"wearer": {"height_m": "tall"}})",
       {},
       "config: wearer.height_m must be a number, got \"tall\""},
      {"unknown top-level key",
       R"({"sources": {}})",
       {},
       "config: unknown key sources (allowed: source, wearer, classifier, storage, episodes, summaries, http, "
       "uplink, hub, logging)"},
      {"unknown key in a section",
       R"({"http": {"bind": "::1", "prt": 80}})",
       {},
       "config: unknown key http.prt (allowed in http: enabled, bind, port, web_root, tls, allow_plain_remote, "
       "threads, password_threads, password_queue, "
       "max_header_bytes, max_body_bytes, max_target_bytes, read_timeout_s, idle_timeout_s, max_connections, "
       "max_connections_per_address, max_stream_clients, summaries_cache_s, requests_per_s_per_token, stream_rate_hz, "
       "stream_history_s, "
       "stream_queue_messages, stream_slow_close_s, stream_send_buffer_bytes, stream_idle_timeout_s, "
       "stream_max_message_bytes, session_idle_min, session_max_h, "
       "login_max_failures, login_window_s, login_lockout_s, login_tracked_max)"},
      {"unknown --set key",
       nullptr,
       {"wearer.weight_kg=70"},
       "config: unknown key wearer.weight_kg (allowed in wearer: height_m, group, time_zone, id, name)"},
      {"unknown nested key",
       R"({"source": {"tcp": {"host": "x"}}})",
       {},
       "config: unknown key source.tcp (allowed in source: kind, path, host, port, baud, format, "
       "replay_speed, replay_start, replay_loop, seed, faults, silence_timeout_s, backoff_initial_s, "
       "backoff_max_s)"},
      {"an object set as a value",
       nullptr,
       {"episodes.min_duration_s=5"},
       "config: episodes.min_duration_s is an object: set its members one by one, e.g. --set "
       "episodes.min_duration_s.standing=... (members: standing, walking, off_feet)"},
      {"a member of a value",
       nullptr,
       {"wearer.height_m.x=1"},
       "config: unknown key wearer.height_m.x: wearer.height_m is a value, not an object"},
      {"an integer range printed as integers",
       nullptr,
       {"source.seed=-1"},
       "config: source.seed must be between 0 and 4294967295, got -1"},
      {"a replay start without an offset",
       nullptr,
       {"source.replay_start=2026-12-16T08:00:00"},
       "config: source.replay_start must be an ISO-8601 time with Z or an offset such as 2026-12-16T08:00:00Z, "
       "got \"2026-12-16T08:00:00\""},
      {"section not an object", R"({"source": "serial"})", {}, "config: source must be an object, got \"serial\""},
      {"file not an object", R"([1, 2])", {}, "config: the file must be an object, got [1,2]"},
      {"bad kind",
       R"({"source": {"kind": "usb"}})",
       {},
       "config: source.kind must be one of serial, tcp, replay, simulator, got \"usb\""},
      {"bad baud",
       R"({"source": {"baud": 115201}})",
       {},
       "config: source.baud must be one of 9600, 19200, 38400, 57600, 115200, 230400, 460800, "
       "921600, got 115201"},
      {"port not an integer", R"({"http": {"port": 80.5}})", {}, "config: http.port must be an integer, got 80.5"},
      {"port out of range", nullptr, {"http.port=70000"}, "config: http.port must be between 0 and 65535, got 70000"},
      {"wearer id with a slash",
       nullptr,
       {"wearer.id=a/b"},
       "config: wearer.id must be 1 to 64 letters, digits, - or _ (or empty: a random id kept in the database), got "
       "\"a/b\""},
      {"plain HTTP on a public address",
       nullptr,
       {"http.bind=0.0.0.0"},
       "config: http.bind \"0.0.0.0\" is not a loopback address: without TLS that needs http.allow_plain_remote=true"},
      {"TLS half set",
       nullptr,
       {"http.tls.cert=/x.pem"},
       "config: http.tls.cert and http.tls.key must be set together"},
      {"uplink without a token",
       nullptr,
       {"uplink.url=http://127.0.0.1:8090"},
       "config: uplink.url and uplink.token must be set together (the token is the home's device token, made at the "
       "hub)"},
      {"uplink not http",
       nullptr,
       {"uplink.url=ftp://hub", "uplink.token=t"},
       "config: uplink.url must start with http:// or https://, got \"ftp://hub\""},
      {"uplink CA file over plain http",
       nullptr,
       {"uplink.url=http://hub", "uplink.token=t", "uplink.ca_file=/etc/hostname"},
       "config: uplink.ca_file applies to an https:// uplink.url only, got the url \"http://hub\""},
      {"uplink CA file missing",
       nullptr,
       {"uplink.url=https://hub", "uplink.token=t", "uplink.ca_file=/nonexistent/ca.pem"},
       "config: uplink.ca_file must be a readable PEM file of the CAs that sign the hub's certificate, got "
       "\"/nonexistent/ca.pem\""},
      {"uplink CA file a folder",
       nullptr,
       {"uplink.url=https://hub", "uplink.token=t", "uplink.ca_file=/tmp"},
       "config: uplink.ca_file must be a readable PEM file of the CAs that sign the hub's certificate, got "
       "\"/tmp\""},
      {"uplink without storage",
       nullptr,
       {"uplink.url=http://hub", "uplink.token=t", "storage.database="},
       "config: uplink.url needs storage.database: the outbox of what the hub has not acknowledged lives there"},
      {"uplink backoff reversed",
       nullptr,
       {"uplink.retry_initial_s=100", "uplink.retry_max_s=10"},
       "config: uplink.retry_initial_s must be at most uplink.retry_max_s (10), got 100"},
      {"hub pool empty", nullptr, {"hub.pool_size=0"}, "config: hub.pool_size must be between 1 and 256, got 0"},
      {"no failed login allowed",
       nullptr,
       {"http.login_max_failures=0"},
       "config: http.login_max_failures must be between 1 and 1000, got 0"},
      {"port as a string",
       R"({"source": {"port": "7000"}})",
       {},
       "config: source.port must be an integer, got \"7000\""},
      {"path of the wrong type", R"({"source": {"path": 3}})", {}, "config: source.path must be a string, got 3"},
      {"bad method",
       nullptr,
       {"classifier.method=svm"},
       "config: classifier.method must be one of ann, tam, cop_w, got \"svm\""},
      {"bad group",
       R"({"wearer": {"group": "athlete"}})",
       {},
       "config: wearer.group must be one of healthy, patient, got \"athlete\""},
      {"bad simulator faults",
       nullptr,
       {"source.faults=lots"},
       "config: source.faults must be none, bluetooth, harsh or a fault list, got \"lots\": "
       "expected KEY=VALUE, got 'lots'"},
      {"bad log level",
       nullptr,
       {"logging.level=verbose"},
       "config: logging.level must be one of debug, info, warning, error, got \"verbose\""},
      {"silence timeout too short",
       nullptr,
       {"source.silence_timeout_s=0"},
       "config: source.silence_timeout_s must be between 0.1 and 600, got 0"},
      {"serial without a path",
       nullptr,
       {"source.kind=serial"},
       "config: source.path must be set when source.kind is serial"},
      {"replay without a path",
       nullptr,
       {"source.kind=replay"},
       "config: source.path must be set when source.kind is replay"},
      {"backoff start above its cap",
       nullptr,
       {"source.backoff_initial_s=40", "source.backoff_max_s=10"},
       "config: source.backoff_initial_s must be at most source.backoff_max_s (10), got 40"},
      {"raw samples not a boolean",
       nullptr,
       {"storage.raw_samples=yes"},
       "config: storage.raw_samples must be true or false, got \"yes\""},
      {"raw retention too short",
       R"({"storage": {"raw_retention_days": 0}})",
       {},
       "config: storage.raw_retention_days must be between 1 and 3650, got 0"},
      {"negative minimum duration",
       R"({"episodes": {"min_duration_s": {"walking": -1}}})",
       {},
       "config: episodes.min_duration_s.walking must be between 0 and 600, got -1"},
      {"minimum standing from --set",
       nullptr,
       {"episodes.min_duration_s.standing=601"},
       "config: episodes.min_duration_s.standing must be between 0 and 600, got 601"},
      {"minimum off feet of the wrong type",
       nullptr,
       {"episodes.min_duration_s.off_feet=long"},
       "config: episodes.min_duration_s.off_feet must be a number, got \"long\""},
      {"minimum durations not an object",
       R"({"episodes": {"min_duration_s": 3}})",
       {},
       "config: episodes.min_duration_s must be an object, got 3"},
      {"unknown state",
       R"({"episodes": {"min_duration_s": {"sitting": 3}}})",
       {},
       "config: unknown key episodes.min_duration_s.sitting (allowed in episodes.min_duration_s: "
       "standing, walking, off_feet)"},
      {"merge gap too long",
       nullptr,
       {"episodes.merge_gap_s=61"},
       "config: episodes.merge_gap_s must be between 0 and 60, got 61"},
      {"negative settle",
       R"({"episodes": {"settle_s": -0.5}})",
       {},
       "config: episodes.settle_s must be between 0 and 60, got -0.5"},
      {"fractional steps",
       nullptr,
       {"episodes.min_walking_steps=8.5"},
       "config: episodes.min_walking_steps must be an integer, got 8.5"},
      {"too many steps",
       nullptr,
       {"episodes.min_walking_steps=1001"},
       "config: episodes.min_walking_steps must be between 0 and 1000, got 1001"},
      {"gap inside too long",
       R"({"episodes": {"max_gap_inside_s": 601}})",
       {},
       "config: episodes.max_gap_inside_s must be between 0 and 600, got 601"},
      {"unknown episode key",
       R"({"episodes": {"min_bout_s": 3}})",
       {},
       "config: unknown key episodes.min_bout_s (allowed in episodes: min_duration_s, merge_gap_s, "
       "settle_s, min_walking_steps, max_gap_inside_s)"},
      {"validity beyond a day",
       nullptr,
       {"summaries.valid_min_coverage_h=26"},
       "config: summaries.valid_min_coverage_h must be between 0 and 25, got 26"},
      {"--set without =", nullptr, {"wearer.height_m"}, "config: --set expects key=value, got \"wearer.height_m\""},
      {"syntax error",
       "{\n  \"wearer\": {\"height_m\": 1.7,}\n}",
       {},
       "config: FILE: parse error at line 2, column 30: syntax error while parsing object key - "
       "unexpected '}'; expected string literal"},
      {"an override that is not UTF-8 (found by fuzzing: it escaped as an exception)",
       nullptr,
       {"source.kind=\x9d"},
       "config: --set source.kind: the value is not valid UTF-8"},
      {"a number beyond a double (found by fuzzing: it escaped as an exception)",
       "{\"wearer\": {\"height_m\": 1e999}}",
       {},
       "config: FILE: number overflow parsing '1e999'"},
  };
  for (const auto& c : cases) {
    std::optional<temp_file> f;
    if (c.file) f.emplace(c.file);
    std::string expected = c.message;
    if (f) {
      const auto at = expected.find("FILE");
      if (at != std::string::npos) expected.replace(at, 4, f->path.string());
    }
    EXPECT_EQ(error_of(f ? std::optional(f->path.string()) : std::nullopt, c.sets), expected) << c.legend;
  }
}

TEST(config_loader, a_missing_file_names_the_file_and_the_reason) {
  EXPECT_EQ(error_of("/nonexistent/insoled.json", {}),
            "config: cannot read /nonexistent/insoled.json: No such file or directory");
}

TEST(config_loader, a_time_zone_must_exist) {
  if (!std::filesystem::exists("/usr/share/zoneinfo/Europe/Berlin")) GTEST_SKIP() << "no tzdata";
  EXPECT_EQ(load_config(std::nullopt, {"wearer.time_zone=Europe/Berlin"}).wearer.time_zone, "Europe/Berlin");
  EXPECT_EQ(error_of(std::nullopt, {"wearer.time_zone=Mars/Olympus"}),
            "config: wearer.time_zone must be an IANA time zone name such as Europe/Berlin, got "
            "\"Mars/Olympus\"");
}
