#pragma once
// A field of a running process's /proc/PID/status in kB (VmRSS, VmHWM, ...): for the tests and
// benchmarks that watch a daemon's memory. -1 when the process or the field is not there.

#include <fstream>
#include <string>
#include <sys/types.h>

namespace insoled::test {

inline long proc_status_kb(pid_t pid, const std::string& field) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(field + ":", 0) == 0) return std::stol(line.substr(field.size() + 1));
  return -1;
}

}  // namespace insoled::test
