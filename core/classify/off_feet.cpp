#include "core/classify/off_feet.hpp"

#include <algorithm>

namespace insoled::core {

off_feet_detector::off_feet_detector(const off_feet_params& p)
    : p_(p), ring_(std::max<std::size_t>(1, p.window_n)), reference_n_(p.standing_load_n) {
  learnt_.reserve(p.learn_blocks);
  scratch_.reserve(p.learn_blocks);
}

void off_feet_detector::reset() {
  fill_ = next_ = 0;
  sum_ = 0;
  block_n_ = block_walking_n_ = 0;
  block_sum_ = 0;
}

void off_feet_detector::end_block() {
  const double mean_n = block_sum_ / static_cast<double>(block_n_);
  const bool on_feet = mean_n >= p_.fraction * reference_n_ || 2 * block_walking_n_ > block_n_;
  block_n_ = block_walking_n_ = 0;
  block_sum_ = 0;
  if (!on_feet) return;
  if (learnt_.size() < p_.learn_blocks) learnt_.push_back(mean_n);
  else learnt_[learnt_next_] = mean_n;
  learnt_next_ = (learnt_next_ + 1) % p_.learn_blocks;
  if (learnt_.size() < off_feet_params::learn_min_blocks) return;
  scratch_.assign(learnt_.begin(), learnt_.end());
  const auto k = static_cast<std::size_t>(off_feet_params::learn_quantile * static_cast<double>(scratch_.size() - 1));
  std::nth_element(scratch_.begin(), scratch_.begin() + static_cast<std::ptrdiff_t>(k), scratch_.end());
  reference_n_ = std::clamp(scratch_[k], off_feet_params::learn_min_share * p_.standing_load_n,
                            off_feet_params::learn_max_share * p_.standing_load_n);
}

bool off_feet_detector::push(double grf_n, bool method_walking) {
  if (p_.standing_load_n <= 0) return false;
  if (fill_ == ring_.size()) sum_ -= ring_[next_];
  else ++fill_;
  ring_[next_] = grf_n;
  sum_ += grf_n;
  next_ = (next_ + 1) % ring_.size();
  if (next_ == 0) {  // once per lap, re-add from scratch so the running sum never drifts
    sum_ = 0;
    for (std::size_t k = 0; k < fill_; ++k) sum_ += ring_[k];
  }
  const bool off = sum_ / static_cast<double>(fill_) < p_.fraction * reference_n_;
  if (p_.learn_blocks > 0) {
    block_sum_ += grf_n;
    block_walking_n_ += method_walking;
    if (++block_n_ == ring_.size()) end_block();
  }
  return off;
}

}  // namespace insoled::core
