#include "core/off_feet.hpp"

#include <algorithm>

namespace insoled::core {

off_feet_detector::off_feet_detector(const off_feet_params& p) : p_(p), ring_(std::max<std::size_t>(1, p.window_n)) {}

void off_feet_detector::reset() {
  fill_ = next_ = 0;
  sum_ = 0;
}

bool off_feet_detector::push(double grf_n) {
  if (fill_ == ring_.size()) sum_ -= ring_[next_];
  else ++fill_;
  ring_[next_] = grf_n;
  sum_ += grf_n;
  next_ = (next_ + 1) % ring_.size();
  if (next_ == 0) {  // once per lap, re-add from scratch so the running sum never drifts
    sum_ = 0;
    for (std::size_t k = 0; k < fill_; ++k) sum_ += ring_[k];
  }
  return p_.standing_load_n > 0 && sum_ / static_cast<double>(fill_) < p_.threshold_n();
}

}  // namespace insoled::core
