#pragma once
// What a test reads from the log of an `insoled run` that has stopped.

#include <cstdint>
#include <regex>
#include <string>

namespace insoled::test {

// The samples the daemon says it classified ("stopped after N s: M samples classified"); 0 when
// the line is missing.
inline std::uint64_t classified_in(const std::string& log) {
  std::smatch m;
  static const std::regex re("stopped after [0-9]+ s: ([0-9]+) samples classified");
  return std::regex_search(log, m, re) ? std::stoull(m[1]) : 0;
}

}  // namespace insoled::test
