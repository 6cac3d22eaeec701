#include "core/sim/sim_link_faults.hpp"

#include <charconv>
#include <cmath>

namespace insoled::core {

namespace {

bool to_double(std::string_view s, double& out) {
  const auto* end = s.data() + s.size();
  auto [p, ec] = std::from_chars(s.data(), end, out);
  return ec == std::errc{} && p == end && std::isfinite(out);
}

bool parse_item(std::string_view key, std::string_view value, link_fault_spec& f, std::string& why) {
  double a = 0, b = 0;
  const auto colon = value.find(':');
  const bool two = colon != std::string_view::npos;
  const auto first = two ? value.substr(0, colon) : value;
  if (!to_double(first, a)) return why = "bad number '" + std::string(first) + "' for " + std::string(key), false;
  if (two && !to_double(value.substr(colon + 1), b))
    return why = "bad number '" + std::string(value.substr(colon + 1)) + "' for " + std::string(key), false;
  auto probability = [&](double& into) {
    if (two || a < 0 || a > 1) return why = std::string(key) + " takes a probability in [0, 1]", false;
    into = a;
    return true;
  };
  if (key == "drop") return probability(f.drop_p);
  if (key == "garble") return probability(f.garble_p);
  if (key == "burst") {
    if (a < 0 || a > 1 || (two && (b < 1 || b > 4096 || b != std::floor(b))))
      return why = "burst takes P[:N] with P in [0, 1] and N in 1..4096", false;
    f.burst_p = a;
    if (two) f.burst_max_bytes = static_cast<int>(b);
    return true;
  }
  if (key == "silence") {
    if (!two || a <= 0 || b <= 0) return why = "silence takes EVERY_S:DURATION_S, both > 0", false;
    f.silence_every_s = a;
    f.silence_s = b;
    return true;
  }
  if (key == "drift") {
    if (two || std::abs(a) > 1e5) return why = "drift takes PPM in -100000..100000", false;
    f.drift_ppm = a;
    return true;
  }
  return why = "unknown fault '" + std::string(key) + "' (drop, garble, burst, silence, drift)", false;
}

}  // namespace

std::optional<link_fault_spec> parse_link_fault_spec(std::string_view spec, std::string* error) {
  std::string why;
  if (spec == "none" || spec.empty()) return link_fault_spec{};
  if (spec == "bluetooth")
    return parse_link_fault_spec("drop=0.002,garble=0.0005,burst=0.0005:16,silence=600:3,drift=40", error);
  if (spec == "harsh")
    return parse_link_fault_spec("drop=0.02,garble=0.005,burst=0.005:32,silence=60:2,drift=-150", error);
  link_fault_spec f;
  while (!spec.empty()) {
    const auto comma = spec.find(',');
    const auto item = spec.substr(0, comma);
    spec = comma == std::string_view::npos ? std::string_view{} : spec.substr(comma + 1);
    const auto eq = item.find('=');
    if (eq == std::string_view::npos || eq == 0) {
      why = "expected KEY=VALUE, got '" + std::string(item) + "'";
    } else if (parse_item(item.substr(0, eq), item.substr(eq + 1), f, why)) {
      continue;
    }
    if (error) *error = why;
    return std::nullopt;
  }
  return f;
}

link_faults::link_faults(const link_fault_spec& spec, std::uint64_t seed) : spec_(spec), rng_(seed) {}

bool link_faults::delivered(double t_s) {
  const double dt = t_s - last_t_s_;
  last_t_s_ = t_s;
  if (t_s < silent_until_s_) return false;
  if (spec_.silence_every_s > 0 && dt > 0 && rng_.chance(dt / spec_.silence_every_s)) {
    silent_until_s_ = t_s + spec_.silence_s;
    return false;
  }
  return !(spec_.drop_p > 0 && rng_.chance(spec_.drop_p));
}

std::uint32_t link_faults::device_t_ms(double t_s) const {
  const double ms = std::floor(t_s * 1000.0 * (1 + spec_.drift_ppm * 1e-6));
  return static_cast<std::uint32_t>(static_cast<std::uint64_t>(std::max(0.0, ms)) & 0xffffffffULL);
}

std::string link_faults::burst() {
  if (!(spec_.burst_p > 0 && rng_.chance(spec_.burst_p))) return {};
  std::string out(1 + static_cast<std::size_t>(rng_.uniform() * spec_.burst_max_bytes), '\0');
  for (auto& c : out) c = static_cast<char>(rng_.next_u64() & 0xff);
  return out;
}

void link_faults::garble(std::string& frame) {
  if (frame.empty() || !(spec_.garble_p > 0 && rng_.chance(spec_.garble_p))) return;
  const int n = 1 + static_cast<int>(rng_.uniform() * 3);
  for (int k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(rng_.uniform() * static_cast<double>(frame.size()));
    frame[i] = static_cast<char>(frame[i] ^ static_cast<char>(1 + (rng_.next_u64() % 255)));
  }
}

}  // namespace insoled::core
