#include "config/config_options.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "config/config_error.hpp"
#include "core/base/text_buffer.hpp"
#include "core/insole/sensor_layout.hpp"

namespace insoled::config::detail {

namespace {

using nlohmann::json;

[[noreturn]] void reject(std::string_view key, const std::string& allowed, const json& value) {
  throw config_error(std::string(key) + " must be " + allowed + ", got " + value.dump());
}

// A number in [lo, hi].
template <class Member>
option real(std::string_view key, double lo, double hi, Member member) {
  return {key, [key, lo, hi, member](const json& v, daemon_config& c) {
            if (!v.is_number()) reject(key, "a number", v);
            const double x = v.get<double>();
            if (!(x >= lo && x <= hi))
              reject(key, "between " + core::shortest_decimal(lo) + " and " + core::shortest_decimal(hi), v);
            member(c) = x;
          }};
}

template <class Member>
option integer(std::string_view key, double lo, double hi, Member member) {
  return {key, [key, lo, hi, member](const json& v, daemon_config& c) {
            if (!v.is_number()) reject(key, "an integer", v);
            const double x = v.get<double>();
            if (x != std::floor(x)) reject(key, "an integer", v);
            if (!(x >= lo && x <= hi))
              reject(key, "between " + core::shortest_decimal(lo) + " and " + core::shortest_decimal(hi), v);
            using target = std::remove_reference_t<decltype(member(c))>;
            member(c) = static_cast<target>(x);
          }};
}

template <class Member>
option flag(std::string_view key, Member member) {
  return {key, [key, member](const json& v, daemon_config& c) {
            if (!v.is_boolean()) reject(key, "true or false", v);
            member(c) = v.get<bool>();
          }};
}

template <class Member>
option text(std::string_view key, Member member) {
  return {key, [key, member](const json& v, daemon_config& c) {
            if (!v.is_string()) reject(key, "a string", v);
            member(c) = v.get<std::string>();
          }};
}

// One of `names`; stores values[i] for names[i].
template <class Member, class T>
option one_of(std::string_view key, std::vector<std::pair<std::string, T>> choices, Member member) {
  return {key, [key, choices = std::move(choices), member](const json& v, daemon_config& c) {
            std::string allowed = "one of ";
            for (std::size_t i = 0; i < choices.size(); ++i) allowed += (i ? ", " : "") + choices[i].first;
            if (!v.is_string() && !v.is_number_integer()) reject(key, allowed, v);
            for (const auto& [name, value] : choices) {
              if ((v.is_string() && v.get<std::string>() == name) ||
                  (v.is_number_integer() && std::to_string(v.get<long long>()) == name)) {
                member(c) = value;
                return;
              }
            }
            reject(key, allowed, v);
          }};
}

template <class T>
std::vector<std::pair<std::string, T>> same(std::initializer_list<T> values) {
  std::vector<std::pair<std::string, T>> out;
  for (const auto& v : values) {
    if constexpr (std::is_same_v<T, std::string>)
      out.emplace_back(v, v);
    else
      out.emplace_back(std::to_string(v), v);
  }
  return out;
}

#define INSOLED_MEMBER(path) \
  [](daemon_config & c) -> auto& { return c.path; }

}  // namespace

const std::vector<option>& options() {
  using S = std::string;
  static const std::vector<option> table = {
      one_of("source.kind",
             std::vector<std::pair<S, source_kind>>{{"serial", source_kind::serial},
                                                    {"tcp", source_kind::tcp},
                                                    {"replay", source_kind::replay},
                                                    {"simulator", source_kind::simulator}},
             INSOLED_MEMBER(source.kind)),
      text("source.path", INSOLED_MEMBER(source.path)),
      text("source.host", INSOLED_MEMBER(source.host)),
      integer("source.port", 1, 65535, INSOLED_MEMBER(source.port)),
      one_of("source.baud", same<std::uint32_t>({9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600}),
             INSOLED_MEMBER(source.baud)),
      one_of("source.format",
             std::vector<std::pair<S, frame_format>>{{"binary", frame_format::binary}, {"text", frame_format::text}},
             INSOLED_MEMBER(source.format)),
      real("source.replay_speed", 0.01, 1000, INSOLED_MEMBER(source.replay_speed)),
      text("source.replay_start", INSOLED_MEMBER(source.replay_start)),
      flag("source.replay_loop", INSOLED_MEMBER(source.replay_loop)),
      integer("source.seed", 0, 4294967295.0, INSOLED_MEMBER(source.seed)),
      text("source.faults", INSOLED_MEMBER(source.faults)),
      real("source.silence_timeout_s", 0.1, 600, INSOLED_MEMBER(source.silence_timeout_s)),
      real("source.backoff_initial_s", 0.01, 60, INSOLED_MEMBER(source.backoff_initial_s)),
      real("source.backoff_max_s", 0.1, 3600, INSOLED_MEMBER(source.backoff_max_s)),
      real("wearer.height_m", core::min_height_m, core::max_height_m, INSOLED_MEMBER(wearer.height_m)),
      one_of("wearer.group", same<S>({"healthy", "patient"}), INSOLED_MEMBER(wearer.group)),
      text("wearer.time_zone", INSOLED_MEMBER(wearer.time_zone)),
      text("wearer.id", INSOLED_MEMBER(wearer.id)),
      text("wearer.name", INSOLED_MEMBER(wearer.name)),
      one_of("classifier.method",
             std::vector<std::pair<S, core::classifier_method>>{{"ann", core::classifier_method::ann},
                                                                {"tam", core::classifier_method::tam},
                                                                {"cop_w", core::classifier_method::cop_w}},
             INSOLED_MEMBER(classifier.method)),
      text("classifier.model", INSOLED_MEMBER(classifier.model)),
      text("storage.database", INSOLED_MEMBER(storage.database)),
      real("storage.checkpoint_interval_s", 0.1, 5, INSOLED_MEMBER(storage.checkpoint_interval_s)),
      flag("storage.raw_samples", INSOLED_MEMBER(storage.raw_samples)),
      real("storage.raw_retention_days", 1, 3650, INSOLED_MEMBER(storage.raw_retention_days)),
      real("episodes.min_duration_s.standing", 0, 600, INSOLED_MEMBER(episodes.min_duration_s[0])),
      real("episodes.min_duration_s.walking", 0, 600, INSOLED_MEMBER(episodes.min_duration_s[1])),
      real("episodes.min_duration_s.off_feet", 0, 600, INSOLED_MEMBER(episodes.min_duration_s[2])),
      real("episodes.merge_gap_s", 0, 60, INSOLED_MEMBER(episodes.merge_gap_s)),
      real("episodes.settle_s", 0, 60, INSOLED_MEMBER(episodes.settle_s)),
      integer("episodes.min_walking_steps", 0, 1000, INSOLED_MEMBER(episodes.min_walking_steps)),
      real("episodes.max_gap_inside_s", 0, 600, INSOLED_MEMBER(episodes.max_gap_inside_s)),
      real("summaries.valid_min_coverage_h", 0, 25, INSOLED_MEMBER(summaries.valid_min_coverage_h)),
      flag("http.enabled", INSOLED_MEMBER(http.enabled)),
      text("http.bind", INSOLED_MEMBER(http.bind)),
      integer("http.port", 0, 65535, INSOLED_MEMBER(http.port)),
      text("http.web_root", INSOLED_MEMBER(http.web_root)),
      text("http.tls.cert", INSOLED_MEMBER(http.tls_cert)),
      text("http.tls.key", INSOLED_MEMBER(http.tls_key)),
      flag("http.allow_plain_remote", INSOLED_MEMBER(http.allow_plain_remote)),
      integer("http.threads", 1, 16, INSOLED_MEMBER(http.threads)),
      integer("http.password_threads", 1, 16, INSOLED_MEMBER(http.password_threads)),
      integer("http.password_queue", 1, 10000, INSOLED_MEMBER(http.password_queue)),
      integer("http.max_header_bytes", 1024, 1048576, INSOLED_MEMBER(http.max_header_bytes)),
      integer("http.max_body_bytes", 1024, 16777216, INSOLED_MEMBER(http.max_body_bytes)),
      integer("http.max_target_bytes", 256, 65536, INSOLED_MEMBER(http.max_target_bytes)),
      real("http.read_timeout_s", 0.1, 3600, INSOLED_MEMBER(http.read_timeout_s)),
      real("http.idle_timeout_s", 0.1, 86400, INSOLED_MEMBER(http.idle_timeout_s)),
      integer("http.max_connections", 1, 100000, INSOLED_MEMBER(http.max_connections)),
      integer("http.max_connections_per_address", 1, 100000, INSOLED_MEMBER(http.max_connections_per_address)),
      integer("http.max_stream_clients", 0, 100000, INSOLED_MEMBER(http.max_stream_clients)),
      real("http.summaries_cache_s", 0, 60, INSOLED_MEMBER(http.summaries_cache_s)),
      real("http.requests_per_s_per_token", 0.1, 1e7, INSOLED_MEMBER(http.requests_per_s_per_token)),
      real("http.stream_rate_hz", 0.1, 100, INSOLED_MEMBER(http.stream_rate_hz)),
      real("http.stream_history_s", 0, 60, INSOLED_MEMBER(http.stream_history_s)),
      integer("http.stream_queue_messages", 16, 100000, INSOLED_MEMBER(http.stream_queue_messages)),
      real("http.stream_slow_close_s", 0.1, 600, INSOLED_MEMBER(http.stream_slow_close_s)),
      integer("http.stream_send_buffer_bytes", 4096, 16777216, INSOLED_MEMBER(http.stream_send_buffer_bytes)),
      real("http.stream_idle_timeout_s", 1, 3600, INSOLED_MEMBER(http.stream_idle_timeout_s)),
      integer("http.stream_max_message_bytes", 256, 1048576, INSOLED_MEMBER(http.stream_max_message_bytes)),
      real("http.session_idle_min", 1, 10080, INSOLED_MEMBER(http.auth.session_idle_min)),
      real("http.session_max_h", 0.1, 720, INSOLED_MEMBER(http.auth.session_max_h)),
      integer("http.login_max_failures", 1, 1000, INSOLED_MEMBER(http.auth.login_max_failures)),
      real("http.login_window_s", 1, 86400, INSOLED_MEMBER(http.auth.login_window_s)),
      real("http.login_lockout_s", 1, 86400, INSOLED_MEMBER(http.auth.login_lockout_s)),
      integer("http.login_tracked_max", 100, 1000000, INSOLED_MEMBER(http.auth.login_tracked_max)),
      text("uplink.url", INSOLED_MEMBER(uplink.url)),
      text("uplink.token", INSOLED_MEMBER(uplink.token)),
      text("uplink.ca_file", INSOLED_MEMBER(uplink.ca_file)),
      integer("uplink.max_batch_items", 1, 100000, INSOLED_MEMBER(uplink.max_batch_items)),
      integer("uplink.max_batch_bytes", 4096, 16777216, INSOLED_MEMBER(uplink.max_batch_bytes)),
      real("uplink.retry_initial_s", 0.01, 600, INSOLED_MEMBER(uplink.retry_initial_s)),
      real("uplink.retry_max_s", 0.1, 86400, INSOLED_MEMBER(uplink.retry_max_s)),
      real("uplink.status_interval_s", 0.1, 3600, INSOLED_MEMBER(uplink.status_interval_s)),
      real("uplink.timeout_s", 0.1, 600, INSOLED_MEMBER(uplink.timeout_s)),
      text("hub.database_url", INSOLED_MEMBER(hub.database_url)),
      integer("hub.pool_size", 1, 256, INSOLED_MEMBER(hub.pool_size)),
      integer("hub.max_batch_items", 1, 1000000, INSOLED_MEMBER(hub.max_batch_items)),
      one_of("logging.level",
             std::vector<std::pair<S, log_level>>{{"debug", log_level::debug},
                                                  {"info", log_level::info},
                                                  {"warning", log_level::warning},
                                                  {"error", log_level::error}},
             INSOLED_MEMBER(logging.level)),
  };
  return table;
}

}  // namespace insoled::config::detail
