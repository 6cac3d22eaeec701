#pragma once
// uplink.url taken apart: "http[s]://host[:port][/prefix]". Pure.

#include <cstdint>
#include <optional>
#include <string>

namespace insoled::server::uplink {

struct hub_url {
  bool tls = false;
  std::string host;
  std::uint16_t port = 80;
  std::string prefix;  // "" or "/clinic" (no trailing slash): the API is at prefix + "/api/v1/"
};

// nullopt for anything else (no scheme, an empty host, a port out of range, a query).
std::optional<hub_url> parse_hub_url(const std::string& url);

}  // namespace insoled::server::uplink
