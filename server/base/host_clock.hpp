#pragma once
// Host time for samples: wall-clock seconds since the Unix epoch, but advancing with the steady
// clock, so that an NTP step while the daemon runs bends no time stamp and never runs backwards.
// The wall clock is read once, at the first call. Thread-safe.

#include <chrono>

namespace insoled::server {

inline double host_now_s() {
  using namespace std::chrono;
  static const double offset_s = duration<double>(system_clock::now().time_since_epoch()).count() -
                                 duration<double>(steady_clock::now().time_since_epoch()).count();
  return duration<double>(steady_clock::now().time_since_epoch()).count() + offset_s;
}

}  // namespace insoled::server
