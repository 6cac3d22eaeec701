#include "core/wire/device_time.hpp"

namespace insoled::core {

std::int64_t device_time::elapsed_ms(std::uint32_t t_ms) {
  if (!started_) {
    started_ = true;
  } else {
    const std::uint32_t step = t_ms - last_raw_ms_;  // modular: a wrap is a small forward step
    if (step == 0 || step >= (std::uint32_t{1} << 31)) {
      elapsed_ms_ += period_ms_;
      ++clock_resets_;
    } else {
      elapsed_ms_ += step;
    }
  }
  last_raw_ms_ = t_ms;
  return elapsed_ms_;
}

std::int64_t device_time::elapsed_ms(std::uint32_t t_ms, std::uint16_t seq) {
  const bool consecutive = have_seq_ && static_cast<std::uint16_t>(last_seq_ + 1) == seq;
  have_seq_ = true;
  last_seq_ = seq;
  if (started_ && consecutive && !glitched_) {
    const std::uint32_t step = t_ms - last_raw_ms_;
    if (step == 0 || step > 2 * period_ms_) {
      glitched_ = true;
      ++clock_resets_;
      elapsed_ms_ += period_ms_;
      last_raw_ms_ += period_ms_;  // where a good stamp would have been
      return elapsed_ms_;
    }
  }
  if (glitched_ && consecutive && started_) {
    glitched_ = false;
    const std::uint32_t step = t_ms - last_raw_ms_;
    if (step != 0 && step <= 2 * period_ms_) {  // back on the old clock: the glitch was one stamp
      elapsed_ms_ += step;
      last_raw_ms_ = t_ms;
      return elapsed_ms_;
    }
    elapsed_ms_ += period_ms_;  // still off: the clock restarted; continue from this stamp
    last_raw_ms_ = t_ms;
    return elapsed_ms_;
  }
  glitched_ = false;
  return elapsed_ms(t_ms);
}

}  // namespace insoled::core
