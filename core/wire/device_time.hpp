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
  // The same, with the frame's seq (PROTOCOL.md section 2): when it follows the previous frame's
  // directly (seq + 1, no sample lost), the clock cannot have moved more than two periods, so a
  // larger step, or one back, is a glitch of the stamp: the sample goes one period after the
  // previous one, counted in clock_resets(), and the clock keeps its old base, so that the next
  // good stamp carries on as if the glitch had not been. Two glitches in a row re-base the clock
  // (the device clock did restart).
  std::int64_t elapsed_ms(std::uint32_t t_ms, std::uint16_t seq);

  std::uint64_t clock_resets() const { return clock_resets_; }

 private:
  std::uint32_t period_ms_;
  bool started_ = false;
  std::uint32_t last_raw_ms_ = 0;
  std::int64_t elapsed_ms_ = 0;
  std::uint64_t clock_resets_ = 0;
  bool have_seq_ = false;
  std::uint16_t last_seq_ = 0;
  bool glitched_ = false;  // the previous frame was a glitch
};

}  // namespace insoled::core
