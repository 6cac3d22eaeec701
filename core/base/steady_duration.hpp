#pragma once
// Seconds as a double (configuration, backoff arithmetic) to the steady clock's duration, for
// timers and condition-variable waits. Rounds toward zero to the clock's tick (nanoseconds here).

#include <chrono>

namespace insoled::core {

inline std::chrono::steady_clock::duration steady_duration(double seconds_s) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds_s));
}

}  // namespace insoled::core
