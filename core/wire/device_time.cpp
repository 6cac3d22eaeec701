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

}  // namespace insoled::core
