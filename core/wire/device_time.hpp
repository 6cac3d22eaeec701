#pragma once
// Recording time from the device clock (PROTOCOL.md section 2: t_ms wraps at 2^32 ms), for
// decoded streams: seconds since the first good frame, strictly increasing.
//
// Rules: a forward step of the 32-bit clock (mod 2^32, below 2^31 ms) is elapsed time, so a wrap
// is seamless. A step of 0 (a repeated sample) or backwards (the device restarted) cannot be
// placed on the old time line: the sample is put one nominal period after the previous one and
// the clock is re-based there; such steps are counted in clock_resets(). Pure; not thread-safe.

#include <cstdint>

namespace insoled::core {

class device_time {
 public:
  // REQUIRES: period_ms > 0 (10 ms at the nominal 100 Hz).
  explicit device_time(std::uint32_t period_ms = 10) : period_ms_(period_ms) {}

  // Milliseconds since the first frame for a frame stamped t_ms; frames come in arrival order.
  std::int64_t elapsed_ms(std::uint32_t t_ms);

  std::uint64_t clock_resets() const { return clock_resets_; }

 private:
  std::uint32_t period_ms_;
  bool started_ = false;
  std::uint32_t last_raw_ms_ = 0;
  std::int64_t elapsed_ms_ = 0;
  std::uint64_t clock_resets_ = 0;
};

}  // namespace insoled::core
