#pragma once
// One HTTP/1.1 POST of a JSON body to the hub, on a connection of its own, bounded in time
// (connect, write and read together within timeout_s) and in the answer's size (1 MiB). Plain
// HTTP; uplink.url https:// is refused at start (config/config_loader.cpp) until the TLS client
// is built.
//
// Threading: any thread; blocking. Errors: std::runtime_error (one line: cannot resolve,
// connect, timed out, reset, an answer too large or not HTTP).

#include <string>

#include "server/uplink/hub_url.hpp"

namespace insoled::server::uplink {

struct post_result {
  unsigned status = 0;
  std::string body;
};

post_result post_json(const hub_url& url, const std::string& path, const std::string& bearer_token,
                      const std::string& body, double timeout_s);

}  // namespace insoled::server::uplink
