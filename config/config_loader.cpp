#include "config/config_loader.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "config/config_error.hpp"
#include "config/config_options.hpp"
#include "core/base/text_buffer.hpp"
#include "core/daily/wall_time.hpp"
#include "core/sim/sim_link_faults.hpp"

namespace insoled::config {

namespace {

using nlohmann::json;

const detail::option* find_option(std::string_view key) {
  for (const auto& o : detail::options())
    if (o.key == key) return &o;
  return nullptr;
}

bool is_section(std::string_view prefix) {
  for (const auto& o : detail::options())
    if (o.key.size() > prefix.size() && o.key.starts_with(prefix) && o.key[prefix.size()] == '.') return true;
  return false;
}

// The keys directly below `prefix` ("" for the top level), for the unknown-key message.
std::string keys_below(std::string_view prefix) {
  std::string out;
  std::string last;
  for (const auto& o : detail::options()) {
    std::string_view k = o.key;
    if (!prefix.empty()) {
      if (!k.starts_with(prefix) || k.size() <= prefix.size() || k[prefix.size()] != '.') continue;
      k.remove_prefix(prefix.size() + 1);
    }
    const std::string head(k.substr(0, k.find('.')));
    if (head == last) continue;
    out += (out.empty() ? "" : ", ") + head;
    last = head;
  }
  return out;
}

[[noreturn]] void unknown_key(const std::string& key) {
  const auto dot = key.rfind('.');
  const std::string parent = dot == std::string::npos ? "" : key.substr(0, dot);
  // A key below a value ("wearer.height_m.x"): the value has no members.
  for (auto at = key.find('.'); at != std::string::npos; at = key.find('.', at + 1))
    if (find_option(key.substr(0, at)))
      throw config_error("unknown key " + key + ": " + key.substr(0, at) + " is a value, not an object");
  if (is_section(key))
    throw config_error(key + " is an object: set its members one by one, e.g. --set " + key + "." +
                       keys_below(key).substr(0, keys_below(key).find(',')) + "=... (members: " + keys_below(key) +
                       ")");
  if (!parent.empty() && !is_section(parent)) unknown_key(parent);
  throw config_error("unknown key " + key + " (allowed" + (parent.empty() ? "" : " in " + parent) + ": " +
                     keys_below(parent) + ")");
}

void apply(const std::string& key, const json& value, daemon_config& c) {
  if (const auto* o = find_option(key)) return o->apply(value, c);
  if (!is_section(key) && !key.empty()) unknown_key(key);
  if (!value.is_object())
    throw config_error((key.empty() ? std::string("the file") : key) + " must be an object, got " + value.dump());
  for (const auto& [name, member] : value.items()) apply(key.empty() ? name : key + "." + name, member, c);
}

json read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw config_error("cannot read " + path + ": " + std::strerror(errno));
  std::stringstream text;
  text << in.rdbuf();
  try {
    return json::parse(text.str(), nullptr, true, /*ignore_comments=*/true);
  } catch (const json::exception& e) {
    // e.what() is "[json.exception.parse_error.101] parse error at line 3, column 5: ...", or
    // "[json.exception.out_of_range.406] number overflow parsing '1e999'": keep the reason.
    std::string what = e.what();
    const auto at = what.find("] ");
    throw config_error(path + ": " + (at == std::string::npos ? what : what.substr(at + 2)));
  }
}

// Whether `text` is UTF-8, by the JSON library's own check (it refuses to write anything else).
bool is_utf8(const std::string& text) {
  try {
    (void)json(text).dump();
    return true;
  } catch (const json::type_error&) {
    return false;
  }
}

void apply_override(const std::string& assignment, daemon_config& c) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw config_error("--set expects key=value, got \"" + assignment + "\"");
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  if (!find_option(key)) unknown_key(key);
  // Everything the configuration holds is UTF-8 (names and zones reach the JSON answers and the
  // dashboard): the parser checks a file, this an override. Found by fuzzing: an invalid byte in
  // a --set value escaped the loader as nlohmann's type_error.316.
  if (!is_utf8(text)) throw config_error("--set " + key + ": the value is not valid UTF-8");
  json value = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (value.is_discarded() || value.is_object() || value.is_array()) value = text;
  apply(key, value, c);
}

void check_combinations(const daemon_config& c) {
  const auto& s = c.source;
  if ((s.kind == source_kind::serial || s.kind == source_kind::replay) && s.path.empty())
    throw config_error(std::string("source.path must be set when source.kind is ") +
                       (s.kind == source_kind::serial ? "serial" : "replay"));
  if (!s.replay_start.empty()) {
    const auto w = core::parse_wall_time(s.replay_start);
    if (!w || !w->utc_offset_s)
      throw config_error(
          "source.replay_start must be an ISO-8601 time with Z or an offset such as "
          "2026-12-16T08:00:00Z, got " +
          json(s.replay_start).dump());
  }
  if (s.kind == source_kind::tcp && s.host.empty())
    throw config_error("source.host must be set when source.kind is tcp");
  if (s.backoff_initial_s > s.backoff_max_s)
    throw config_error("source.backoff_initial_s must be at most source.backoff_max_s (" +
                       core::shortest_decimal(s.backoff_max_s) + "), got " +
                       core::shortest_decimal(s.backoff_initial_s));
  std::string why;
  if (!core::parse_link_fault_spec(s.faults, &why))
    throw config_error("source.faults must be none, bluetooth, harsh or a fault list, got " + json(s.faults).dump() +
                       ": " + why);
  const auto& id = c.wearer.id;
  if (id.size() > 64 || !std::all_of(id.begin(), id.end(), [](char ch) {
        return std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_';
      }))
    throw config_error(
        "wearer.id must be 1 to 64 letters, digits, - or _ (or empty: a random id "
        "kept in the database), got " +
        json(id).dump());
  if (c.wearer.name.empty() || c.wearer.name.size() > 200)
    throw config_error("wearer.name must be 1 to 200 characters, got " + json(c.wearer.name).dump());
  const auto& h = c.http;
  if (h.tls_cert.empty() != h.tls_key.empty())
    throw config_error("http.tls.cert and http.tls.key must be set together");
  if (h.enabled && !is_loopback_host(h.bind) && h.tls_cert.empty() && !h.allow_plain_remote)
    throw config_error("http.bind " + json(h.bind).dump() +
                       " is not a loopback address: without "
                       "TLS that needs http.allow_plain_remote=true");
  const auto& u = c.uplink;
  if (u.url.empty() != u.token.empty())
    throw config_error(
        "uplink.url and uplink.token must be set together (the token is the home's device token, "
        "made at the hub)");
  if (!u.url.empty() && !u.url.starts_with("http://") && !u.url.starts_with("https://"))
    throw config_error("uplink.url must start with http:// or https://, got " + json(u.url).dump());
  if (!u.ca_file.empty()) {
    if (!u.url.starts_with("https://"))
      throw config_error("uplink.ca_file applies to an https:// uplink.url only, got the url " + json(u.url).dump());
    std::error_code fec;
    if (!std::filesystem::is_regular_file(u.ca_file, fec) || ::access(u.ca_file.c_str(), R_OK) != 0)
      throw config_error("uplink.ca_file must be a readable PEM file of the CAs that sign the hub's certificate, got " +
                         json(u.ca_file).dump());
  }
  if (!u.url.empty() && c.storage.database.empty())
    throw config_error(
        "uplink.url needs storage.database: the outbox of what the hub has not acknowledged lives there");
  if (u.retry_initial_s > u.retry_max_s)
    throw config_error("uplink.retry_initial_s must be at most uplink.retry_max_s (" +
                       core::shortest_decimal(u.retry_max_s) + "), got " + core::shortest_decimal(u.retry_initial_s));
  const auto& tz = c.wearer.time_zone;
  const std::filesystem::path zoneinfo = "/usr/share/zoneinfo";
  std::error_code ec;
  if (tz != "UTC" && std::filesystem::is_directory(zoneinfo, ec) &&
      (tz.empty() || tz.find("..") != std::string::npos || tz.front() == '/' ||
       !std::filesystem::is_regular_file(zoneinfo / tz, ec)))
    throw config_error("wearer.time_zone must be an IANA time zone name such as Europe/Berlin, got " + json(tz).dump());
}

}  // namespace

bool is_loopback_host(const std::string& host) {
  return host == "localhost" || host == "::1" || host.starts_with("127.");
}

daemon_config load_config(const std::optional<std::string>& path, const std::vector<std::string>& overrides) {
  daemon_config c;
  if (path) apply("", read_file(*path), c);
  for (const auto& o : overrides) apply_override(o, c);
  check_combinations(c);
  return c;
}

}  // namespace insoled::config
