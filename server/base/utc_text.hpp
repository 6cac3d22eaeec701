#pragma once
// A time as the command line prints it: ISO-8601 in UTC, to the second ("2026-12-16T20:40:00Z").

#include <string>

namespace insoled::server {

// `t_s`: seconds since the Unix epoch.
std::string utc_text(double t_s);
std::string utc_now();

}  // namespace insoled::server
